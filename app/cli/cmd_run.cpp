// dem2d run SCENE.toml [--out FILE.h5] [--set key=value ...] [--checkpoint-every T]
// dem2d run --resume FILE.h5
// How outputs, --overwrite and --resume behave: docs/running.md.
#include "cli/commands.hpp"
#include "cli/threads_option.hpp"
#include "run/simulation.hpp"
#include "scene/scene_toml.hpp"
#include <CLI/CLI.hpp>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace dem2d::cli {

namespace {
struct RunArgs {
  int threads = 1;
  std::string scene, out, resume;
  std::vector<std::string> sets;
  double checkpoint_every = -1;
  bool quiet = false;
  bool overwrite = false;
};

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(fmt::format("cannot open scene file '{}': no such file", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

void add_run(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* sub = app.add_subcommand("run", "run a scene file (TOML, see docs/scenes.md); output is one HDF5 file");
  sub->add_option("scene", args->scene, "scene file (.toml)");
  sub->add_option("--out,-o", args->out, "output HDF5 file (default: the scene's output.file)");
  sub->add_option("--set", args->sets, "override a scene key, e.g. --set materials.sand.mu_s=0.3")->take_all();
  sub->add_option("--checkpoint-every", args->checkpoint_every, "write restartable state every T seconds of simulated time");
  sub->add_option("--resume", args->resume, "continue the run whose output (with a checkpoint) is this HDF5 file");
  sub->add_flag("--quiet,-q", args->quiet, "no progress line or summary");
  sub->add_flag("--overwrite", args->overwrite, "replace an existing output (it stays as it was until this run ends)");
  add_threads_option(sub, args->threads);
  sub->callback([args, sub]() {
    if (sub->count("--checkpoint-every") && !(args->checkpoint_every > 0 && std::isfinite(args->checkpoint_every)))
      throw InputError(fmt::format("--checkpoint-every {}: expected a finite time > 0 in seconds", args->checkpoint_every));
    apply_threads(args->threads);
    install_signal_handlers();
    RunOptions opt;
    opt.quiet = args->quiet;
    opt.checkpoint_every = args->checkpoint_every;
    opt.overwrite = args->overwrite;
    if (!args->resume.empty() && (!args->scene.empty() || !args->out.empty() || !args->sets.empty()))
      throw InputError("run --resume FILE.h5 continues that file with the scene stored in it: give no scene, --out "
                       "or --set with it");
    RunSummary sum;
    if (!args->resume.empty()) {
      Simulation sim = Simulation::resume(args->resume, opt);
      sum = sim.run();
    } else {
      if (args->scene.empty()) throw InputError("run: give a scene file, or --resume FILE.h5");
      opt.scene_text = read_text(args->scene);
      opt.overrides = args->sets;
      opt.out_file = args->out;
      Scene sc = parse_scene(opt.scene_text, args->scene, args->sets);
      Simulation sim(std::move(sc), opt);
      sum = sim.run();
    }
    if (sum.interrupted) std::exit(130);
  });
}

}  // namespace dem2d::cli
