// dem2d prepare [--recipe FILE.toml] [--width W --height H --dmin D --dmax D --pressure P
//               --seed N --placement grid|random --eps E ...] [--set key=value ...] --out sample.h5
// Makes a dense sample by isotropic compression without friction or gravity (thesis 3.7,
// sample/isotropic_compression.hpp) and writes it with its recipe (sample/sample_file.hpp).
// The recipe is the defaults, then the recipe file, then the options given, then --set.
#include "cli/commands.hpp"
#include "cli/threads_option.hpp"
#include "sample/isotropic_compression.hpp"
#include "sample/sample_file.hpp"
#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <memory>

namespace dem2d::cli {

namespace {

struct PrepareArgs {
  int threads = 1;
  std::string recipe_file, out = "sample.h5", placement;
  std::vector<std::string> sets;
  bool quiet = false;
  // Numeric options with the recipe key they set; applied only when given.
  struct Num {
    const char* key;
    const char* flag;
    const char* help;
    double value = 0;
    CLI::Option* opt = nullptr;
  };
  std::vector<Num> nums = {
      {"width", "--width", "sample width [m] (the compressed sample's size; default 0.06)"},
      {"height", "--height", "sample height [m] (default 0.12)"},
      {"dmin", "--dmin", "smallest diameter [m] (default 1e-3)"},
      {"dmax", "--dmax", "largest diameter [m] (default 2e-3)"},
      {"a", "--a", "Voivret shape parameter a (default 1)"},
      {"b", "--b", "Voivret shape parameter b (default 1)"},
      {"pressure", "--pressure", "isotropic stress to reach [Pa] (default 10e3)"},
      {"eps", "--eps", "time step factor, dt = eps sqrt(m_min/kn) (default 0.1)"},
      {"initial_solid_fraction", "--initial-solid-fraction", "solid fraction of the initial box (0: from the placement)"},
      {"max_time", "--max-time", "give up after this much simulated time [s] (default 5)"},
  };
  long long seed = 1;
  CLI::Option* seed_opt = nullptr;
  CLI::Option* placement_opt = nullptr;
};

}  // namespace

void add_prepare(CLI::App& app) {
  auto a = std::make_shared<PrepareArgs>();
  auto* sub = app.add_subcommand(
      "prepare", "make a dense sample by isotropic compression (mu = 0, g = 0, four servo walls) and write it to HDF5");
  sub->add_option("--recipe", a->recipe_file,
                  "recipe file (TOML, flat key = value lines; keys: " + fmt::format("{}", fmt::join(sample::recipe_keys(), ", ")) + ")");
  for (auto& n : a->nums) n.opt = sub->add_option(n.flag, n.value, n.help);
  a->seed_opt = sub->add_option("--seed", a->seed, "random seed of sizes and placement (default 1)");
  a->placement_opt = sub->add_option("--placement", a->placement, "grid (thesis 2.6, default) or random");
  sub->add_option("--set", a->sets, "any recipe key, e.g. --set mu_s=0 --set stress_tolerance=0.005")->take_all();
  sub->add_option("--out,-o", a->out, "sample file to write (.h5; an .xdmf is written beside it)");
  sub->add_flag("--quiet,-q", a->quiet, "no progress line on stderr (the summary is still printed)");
  add_threads_option(sub, a->threads);
  sub->callback([a]() {
    apply_threads(a->threads);
    sample::Recipe r;
    if (!a->recipe_file.empty()) r = sample::read_recipe_toml(a->recipe_file, r);
    // Options over the file: each given option as a one-line recipe, read by the same parser.
    std::string text;
    for (const auto& n : a->nums)
      if (n.opt->count()) text += fmt::format("{} = {:.17g}\n", n.key, n.value);
    if (a->seed_opt->count()) {
      if (a->seed < 0) throw InputError(fmt::format("prepare: --seed {}; expected a whole number >= 0", a->seed));
      text += fmt::format("seed = {}\n", a->seed);
    }
    if (a->placement_opt->count()) text += fmt::format("placement = \"{}\"\n", a->placement);
    if (!text.empty()) r = sample::parse_recipe_toml(text, "(command-line options)", r);
    for (const auto& s : a->sets) {
      if (s.find('=') == std::string::npos)
        throw InputError(fmt::format("prepare: --set '{}'; expected key=value, e.g. --set eps=0.05", s));
      r = sample::parse_recipe_toml(s + "\n", fmt::format("--set {}", s), r);
    }
    const sample::Prepared p = sample::compress_isotropic(r, !a->quiet);
    sample::save_sample(a->out, p);
    fmt::print("{}", sample::summary(p));
    fmt::print("written: {}\n", a->out);
  });
}

}  // namespace dem2d::cli
