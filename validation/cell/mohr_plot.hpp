// The figure of Mohr circles (upper halves) and their envelopes tau = c + sigma tan(phi), equal
// axes so the circles stay round (thesis Figs. 3.20 and 5.23).
#pragma once
#include "validation/cell/mohr_fit.hpp"

#include <string>
#include <vector>

namespace dem2d::cell {

struct MohrSet {
  std::string name;                 // "" for a figure of one set; else the legend's prefix
  std::vector<Circle> circles;
  std::vector<std::string> labels;  // one per circle
  Envelope envelope;
};

// Several sets (CBCT peak, BUCT at failure, ...) share one figure: a set's circles are drawn
// in one dash type, its envelope in black with the same dash type, its tangent points as dots.
// Writes out_png (and its vector twin, .dat and .gp: plot/gnuplot.hpp). Throws InputError.
void plot_mohr(const std::vector<MohrSet>& sets, const std::string& title, const std::string& out_png);

}  // namespace dem2d::cell
