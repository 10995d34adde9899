// A study's summary.json read back into a Report (report_writer.hpp writes it): what the
// assembly of an ensemble (ensemble.hpp) averages. A small JSON reader of its own, for this
// schema only: objects, arrays, strings, numbers, true, false and null (null: NaN).
#pragma once
#include "validation/study/study.hpp"

#include <string>

namespace dem2d::study {

// The study's Report as written: study, size, commit, grains, wall_s, threads, metrics, checks
// and items (its Text is not in summary.json). Throws InputError naming the file and what is
// wrong when it is not such a summary.
Report read_summary_json(const std::string& path);
Report parse_summary_json(const std::string& text, const std::string& source);

}  // namespace dem2d::study
