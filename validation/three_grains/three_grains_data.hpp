// What the three-grain study keeps of its runs for its figures (the Report carries numbers
// only): per friction coefficient, the run's stage-end points and the quasi-static loop.
#pragma once
#include "verification/three_grain_k0.hpp"

#include <string>
#include <vector>

namespace dem2d::three_grains {

// The four branches of the loop (thesis 4.5.5): locked or sliding contacts, loading or
// unloading; the frictionless confinement before them.
enum class Branch { confinement, locked_loading, sliding_loading, locked_unloading, sliding_unloading };
const char* branch_title(Branch b);

struct MuRun {
  double mu = 0;
  verify::three_grain::Run run;                     // stage ends (and states when kept)
  std::vector<verify::three_grain::Point> ref;      // reference at the stage ends
  std::vector<verify::three_grain::RefPoint> dense; // reference along the path
  std::vector<Branch> branch;                       // of every dense point
};

struct Data {
  std::string out;
  std::vector<MuRun> runs;  // ascending mu; runs[0] is mu = 0
  double mu_low = 0.02;     // the thesis's low friction of Fig. 4.13a
  double mu_high = 0.4;     // the rough grains drawn in Figs. 4.10-4.11
};

void draw_figures(const Data& d, const std::string& out);

}  // namespace dem2d::three_grains
