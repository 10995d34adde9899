// Status lines of a study on stderr, one whole line at a time from any pool thread.
#pragma once
#include "validation/study/study.hpp"

#include <string>

namespace dem2d::study {

void say(const Options& o, const std::string& line);

}  // namespace dem2d::study
