// A plotted series of one biaxial test's rows, x and y picked by functions (the biaxial and
// stress-path figures).
#pragma once
#include "plot/pictures.hpp"
#include "validation/biaxial/biaxial_test.hpp"

#include <string>

namespace dem2d::biaxial {

template <class FX, class FY>
plot::Line line_of(const TestResult& t, const std::string& title, const std::string& style, FX fx, FY fy) {
  plot::Line l;
  l.title = title;
  l.style = style;
  for (const auto& r : t.rows) {
    l.x.push_back(fx(r));
    l.y.push_back(fy(r));
  }
  return l;
}

}  // namespace dem2d::biaxial
