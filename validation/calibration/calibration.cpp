#include "validation/calibration/calibration.hpp"

#include "core/types.hpp"
#include "plot/gnuplot.hpp"
#include "scene/scene_patch.hpp"
#include "validation/study/commit_stamp.hpp"
#include "validation/study/ensemble_stats.hpp"
#include "validation/study/json_file.hpp"
#include "validation/study/reading.hpp"
#include "validation/study/report_writer.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>

namespace dem2d::calibration {

namespace fs = std::filesystem;

std::string setting_value(double x) {
  for (int p = 1; p <= 17; ++p) {
    const std::string s = fmt::format("{:.{}g}", x, p);
    if (std::strtod(s.c_str(), nullptr) == x) return s;
  }
  return fmt::format("{:.17g}", x);
}

namespace {

void say(const Options& o, const std::string& m) {
  if (o.progress) fmt::print(stderr, "calibrate: {}\n", m);
}

// One child process: argv, with its standard output and error into log.
struct Child {
  std::vector<std::string> argv;
  std::string log;
};

// Runs the children, at most `jobs` at once; throws InputError naming the first that failed
// and its log.
void run_children(const std::vector<Child>& cs, int jobs) {
  std::map<pid_t, const Child*> live;
  std::size_t next = 0;
  std::string failed;
  while (next < cs.size() || !live.empty()) {
    while (next < cs.size() && int(live.size()) < std::max(1, jobs) && failed.empty()) {
      const Child& c = cs[next++];
      std::vector<char*> av;
      for (const auto& a : c.argv) av.push_back(const_cast<char*>(a.c_str()));
      av.push_back(nullptr);
      const pid_t pid = fork();
      if (pid < 0) throw InputError("calibrate: cannot start a run (fork failed)");
      if (pid == 0) {
        const int fd = ::open(c.log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
        if (fd >= 0) {
          dup2(fd, 1);
          dup2(fd, 2);
          ::close(fd);
        }
        execv(av[0], av.data());
        _exit(127);
      }
      live[pid] = &c;
    }
    if (live.empty()) break;
    int status = 0;
    const pid_t pid = waitpid(-1, &status, 0);
    if (pid < 0) break;
    auto it = live.find(pid);
    if (it == live.end()) continue;
    // exit 1 of a smoke run is a failed asserted check, which a calibration iterate tolerates
    // (its numbers are there); any other end is a failed run
    const bool ok = WIFEXITED(status) && (WEXITSTATUS(status) == 0 || WEXITSTATUS(status) == 1);
    if (!ok && failed.empty()) {
      std::string cmd;
      for (const auto& a : it->second->argv) cmd += (cmd.empty() ? "" : " ") + a;
      failed = fmt::format("calibrate: a run failed ({}): `{}`; its output is in {}",
                           WIFEXITED(status) ? fmt::format("exit {}", WEXITSTATUS(status)) : std::string("killed"),
                           cmd, it->second->log);
    }
    live.erase(it);
  }
  if (!failed.empty()) throw InputError(failed);
}

std::string folder_name(const Options& o, double x) {
  std::string k = o.key.substr(o.key.rfind('.') + 1);
  return fmt::format("{}_{}", k, setting_value(x));
}

std::vector<std::string> common_args(const Options& o, double x, const std::string& folder) {
  return {o.exe, "reproduce", o.study, "--size", o.size, "--seeds", std::to_string(o.seeds), "--out", folder,
          "--set", o.key + "=" + setting_value(x), "--headline-only", "--jobs", "1", "--quiet"};
}

Iterate evaluate(const Options& o, double x, int index) {
  const auto t0 = std::chrono::steady_clock::now();
  Iterate it;
  it.index = index;
  it.x = x;
  it.folder = o.out + "/iterates/" + folder_name(o, x);
  fs::create_directories(it.folder);
  say(o, fmt::format("iterate {}: {} = {} ({} seeds at {} size, {} at once) in {}", index, o.key, setting_value(x),
                     o.seeds, o.size, o.jobs, it.folder));
  std::vector<Child> runs;
  for (int k = 1; k <= o.seeds; ++k) {
    Child c{common_args(o, x, it.folder), it.folder + fmt::format("/seed_{}.log", k)};
    c.argv.push_back("--run");
    c.argv.push_back(fmt::format("{}/seed_{}", o.study, k));
    runs.push_back(c);
  }
  run_children(runs, o.jobs);
  Child as{common_args(o, x, it.folder), it.folder + "/assemble.log"};
  as.argv.push_back("--assemble");
  run_children({as}, 1);
  const std::string sj = it.folder + "/summary.json";
  const study::Json doc = study::read_json_file(sj);
  const study::Json* found = nullptr;
  for (const study::Json& m : study::array_of(doc, "metrics", sj))
    if (study::string_or(m, "name", "") == o.metric) found = &m;
  if (!found)
    throw InputError(fmt::format("calibrate: metric '{}' is not in {}; the study's metrics are listed in its "
                                 "summary.json",
                                 o.metric, sj));
  for (const study::Json& v : study::array_of(*found, "values", sj)) it.values.push_back(study::as_number(v));
  it.unit = study::string_or(*found, "unit", "");
  const study::Spread s = study::spread_of(it.values);
  it.mean = s.mean;
  it.sd = s.sd;
  it.lo95 = s.lo;
  it.hi95 = s.hi;
  it.n = s.n;
  // the runs' own time (the ensemble's summary): a call that finds them complete from an
  // earlier call reports what they cost, not the second it took to find them
  it.wall_s = study::number_or(doc, "wall_s", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  say(o, fmt::format("iterate {}: {} = {}: {} = {:.3f} +- {:.3f} (95 % [{:.3f}, {:.3f}], {} seeds), target {}, {}",
                     index, o.key, setting_value(x), o.metric, it.mean, it.sd, it.lo95, it.hi95, it.n, o.target,
                     study::format_duration(it.wall_s)));
  return it;
}

bool meets(const Options& o, const Iterate& it) {
  return it.lo95 <= o.target && o.target <= it.hi95 && std::abs(it.mean - o.target) <= o.tolerance;
}

struct Ctx {
  const Options* o;
  Result* r;
  std::map<double, std::size_t> done;  // x -> iterate
};

double f_of(double x_solver, void* p) {
  Ctx& c = *static_cast<Ctx*>(p);
  const double res = c.o->resolution;
  const double x = res > 0 ? std::round(x_solver / res) * res : x_solver;
  auto it = c.done.find(x);
  if (it == c.done.end()) {
    c.r->iterates.push_back(evaluate(*c.o, x, int(c.r->iterates.size()) + 1));
    it = c.done.emplace(x, c.r->iterates.size() - 1).first;
  }
  return c.r->iterates[it->second].mean - c.o->target;
}

void write_outputs(const Options& o, Result& r) {
  // the root: linear between the nearest iterates below and above the target
  const Iterate *below = nullptr, *above = nullptr;
  for (const auto& it : r.iterates) {
    if (it.mean <= o.target && (!below || it.mean > below->mean)) below = &it;
    if (it.mean >= o.target && (!above || it.mean < above->mean)) above = &it;
  }
  if (below && above && below != above && above->x != below->x) {
    r.slope = (above->mean - below->mean) / (above->x - below->x);
    r.root = below->x + (o.target - below->mean) / r.slope;
    const Iterate& near = std::abs(below->mean - o.target) < std::abs(above->mean - o.target) ? *below : *above;
    const double se = near.sd / std::sqrt(double(std::max(1, near.n)));
    r.root_se = se / std::abs(r.slope);
    const double half = (near.hi95 - near.lo95) / 2;
    r.root_lo95 = r.root - half / std::abs(r.slope);
    r.root_hi95 = r.root + half / std::abs(r.slope);
  }
  fs::create_directories(o.out);
  const std::string commit = study::source_commit();
  // the figure: metric against the key, each iterate with its 95 % interval and its seeds
  {
    std::vector<const Iterate*> by_x;
    for (const auto& it : r.iterates) by_x.push_back(&it);
    std::sort(by_x.begin(), by_x.end(), [](const Iterate* a, const Iterate* b) { return a->x < b->x; });
    std::string d = "# x mean lo95 hi95 sd n\n";
    for (const auto* it : by_x) d += fmt::format("{} {} {} {} {} {}\n", it->x, it->mean, it->lo95, it->hi95, it->sd, it->n);
    d += "\n\n# x value (one line a seed)\n";
    for (const auto* it : by_x)
      for (double v : it->values) d += fmt::format("{} {}\n", it->x, v);
    double xmin = o.lo, xmax = o.hi;
    for (const auto* it : by_x) { xmin = std::min(xmin, it->x); xmax = std::max(xmax, it->x); }
    const double pad = 0.05 * (xmax - xmin);
    std::string settings = fmt::format(
        "set xlabel {}\nset ylabel {}\nset key outside right top box\nset grid\nset xrange [{}:{}]\n"
        "set title {}\n",
        plot::quote(o.key + " [-]"), plot::quote(o.metric + (r.iterates.empty() ? "" : " [" + r.iterates[0].unit + "]")),
        xmin - pad, xmax + pad,
        plot::quote(fmt::format("calibration of {} on the {} {} ({} seeds, {} size)", o.key, o.study, o.metric, o.seeds,
                                o.size)));
    std::string cmd = fmt::format(
        "plot datafile index 0 using 1:2:3:4 with yerrorbars pt 7 lc rgb 0x1b9e77 title 'ensemble mean, 95 % interval', "
        "datafile index 1 using 1:2 with points pt 1 lc rgb 0x7570b3 title 'each seed', "
        "{} with lines dt 2 lw 2 lc rgb 0xd95f02 title {}",
        o.target, plot::quote(fmt::format("thesis: {} = {}", o.metric, o.target)));
    if (r.slope != 0)
      settings += fmt::format("set arrow from {},graph 0 to {},graph 1 nohead dt 3 lc rgb 0x666666\n"
                              "set label {} at {},graph 0.05 offset 1,0\n",
                              r.root, r.root, plot::quote(fmt::format("root {:.4f}", r.root)), r.root);
    plot::render(plot::prepare_output(o.out + "/calibration_" + o.metric + ".png"), d, settings, cmd);
  }
  // summary.json: every number in full
  {
    study::Json j = study::Json::object();
    j["study"] = o.study;
    j["metric"] = o.metric;
    j["target"] = o.target;
    j["key"] = o.key;
    j["size"] = o.size;
    j["seeds"] = o.seeds;
    j["tolerance"] = o.tolerance;
    j["commit"] = commit;
    j["wall_s"] = r.wall_s;
    j["root"] = r.root;
    j["root_se"] = r.root_se;
    j["slope"] = r.slope;
    j["stopped_at"] = r.stopped_at >= 0 ? study::Json(r.iterates[std::size_t(r.stopped_at)].x) : study::Json();
    j["reason"] = r.reason;
    study::Json iterates = study::Json::array();
    for (const auto& it : r.iterates)
      iterates.push_back(study::Json::object({{"x", it.x},
                                              {"mean", it.mean},
                                              {"sd", it.sd},
                                              {"ci95", study::Json::array({it.lo95, it.hi95})},
                                              {"n", it.n},
                                              {"values", it.values},
                                              {"wall_s", it.wall_s}}));
    j["iterates"] = std::move(iterates);
    study::write_json_file(j, o.out + "/summary.json");
  }
  // report.md
  {
    std::time_t now = std::time(nullptr);
    char date[32];
    std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
    fmt::memory_buffer b;
    auto out = std::back_inserter(b);
    const std::string unit = r.iterates.empty() ? "" : r.iterates[0].unit;
    fmt::format_to(out, "# Calibration: {} so that the {} {} is the thesis's {} {}\n\n", o.key, o.study, o.metric,
                   o.target, unit);
    fmt::format_to(out,
                   "Generated by `dem2d calibrate --study {} --metric {} --target {} --key {} --bracket {},{} --size {} "
                   "--seeds {} --jobs {} --tolerance {}` at commit `{}` on {}. Run time **{}** on {} run(s) at once, "
                   "each on one thread.\n\n",
                   o.study, o.metric, o.target, o.key, o.lo, o.hi, o.size, o.seeds, o.jobs, o.tolerance, commit, date,
                   study::format_duration(r.wall_s), o.jobs);
    fmt::format_to(out,
                   "## Why a calibration\n\n"
                   "At the thesis's parameters as written (the reading `thesis`: psi = 0.5 in eq. 4.6, with the "
                   "shifted-normal rolling resistance as an elastic-plastic rolling spring capped at lambda Fn) "
                   "our biaxial samples are stronger than the thesis's (reports/biaxial/report.md). The literal "
                   "eq. 4.5 (M = -lambda Fn sign(w'), the reading `literal`) adds almost no strength at all "
                   "(docs/model.md). So one parameter, psi, is calibrated in the open, the way DEM users "
                   "calibrate on an element test and predict the rest: the value found is the reading "
                   "`{}` (data/readings/{}.toml), never a default, and every study is run at both readings "
                   "(reports/README.md). No other parameter of the thesis is changed.\n\n",
                   o.reading_name, o.reading_name);
    fmt::format_to(out,
                   "## Method\n\n"
                   "f(x) = (ensemble mean of {} at {} = x) - {}, solved by GSL's Brent bracketing solver from the "
                   "bracket [{}, {}]. Each evaluation is an ensemble of {} samples (sample seeds 1..{}, the same "
                   "recipes as the studies), each an independent run `dem2d reproduce {} --size {} --seeds {} --set "
                   "{}=x --headline-only --run {}/seed_K` (the three main tests only: no readings, no rate or "
                   "time-step checks), then `--assemble`. Stop at the first iterate whose 95 % interval of the mean "
                   "(Student t, n - 1) holds the target and whose mean is within {} {} of it. The root is "
                   "interpolated linearly between the nearest iterates below and above the target; its "
                   "uncertainty is the standard error of the mean there divided by that slope.\n\n",
                   o.metric, o.key, o.target, o.lo, o.hi, o.seeds, o.seeds, o.study, o.size, o.seeds, o.key, o.study,
                   o.tolerance, unit);
    if (!o.bracket_why.empty()) fmt::format_to(out, "The bracket: {}\n\n", o.bracket_why);
    fmt::format_to(out, "Iterates run at {} rounded to {}.\n\n", o.key, o.resolution);
    fmt::format_to(out, "## Iterates\n\n![{} against {}](calibration_{}.png)\n\n", o.metric, o.key, o.metric);
    fmt::format_to(out, "| # | {} | {} mean +- sd [{}] | 95 % interval | mean - target | seeds | each seed | run time (runs summed) | "
                        "folder |\n|---|---|---|---|---|---|---|---|---|\n",
                   o.key, o.metric, unit);
    for (const auto& it : r.iterates) {
      std::string vals;
      for (double v : it.values) vals += (vals.empty() ? "" : ", ") + fmt::format("{:.2f}", v);
      fmt::format_to(out, "| {} | {} | {:.3f} +- {:.3f} | [{:.3f}, {:.3f}] | {:+.3f} | {} | {} | {} | [{}]({}/summary.json) |\n",
                     it.index, setting_value(it.x), it.mean, it.sd, it.lo95, it.hi95, it.mean - o.target, it.n, vals,
                     study::format_duration(it.wall_s), fs::relative(it.folder, o.out).string(),
                     fs::relative(it.folder, o.out).string());
    }
    fmt::format_to(out, "\n## Result\n\n");
    if (r.slope != 0)
      fmt::format_to(out,
                     "Local slope d {}/d x = {:.3f} {} per unit of x. Interpolated root **x = {:.4f}**, standard "
                     "error {:.4f} (95 %: [{:.4f}, {:.4f}]) from the ensemble's scatter at the nearest iterate.\n\n",
                     o.metric, r.slope, unit, r.root, r.root_se, r.root_lo95, r.root_hi95);
    if (r.stopped_at >= 0) {
      const auto& it = r.iterates[std::size_t(r.stopped_at)];
      fmt::format_to(out,
                     "Stopped at iterate {} ({}): {} = {} gives {:.3f} +- {:.3f} {} over {} seeds, 95 % interval "
                     "[{:.3f}, {:.3f}], which holds the target {}. The reading `{}` takes **{} = {}** "
                     "(data/readings/{}.toml).\n",
                     it.index, r.reason, o.key, setting_value(it.x), it.mean, it.sd, unit, it.n, it.lo95, it.hi95,
                     o.target, o.reading_name, o.key, setting_value(it.x), o.reading_name);
    } else {
      fmt::format_to(out, "No iterate met the criterion ({}); no reading was written.\n", r.reason);
    }
    plot::write_file(o.out + "/report.md", fmt::to_string(b));
  }
  // the reading
  if (r.stopped_at >= 0 && !o.reading_file.empty()) {
    const auto& it = r.iterates[std::size_t(r.stopped_at)];
    study::Reading rd;
    rd.name = o.reading_name;
    rd.description = fmt::format(
        "The thesis's model with {} calibrated so that the {} {} ({} size, ensemble of {} seeds) is the thesis's {}: "
        "{} = {} gives {:.2f} +- {:.2f}. Every other parameter as the reading thesis. Made by dem2d calibrate "
        "(reports/calibration/report.md).",
        o.key, o.study, o.metric, o.size, it.n, o.target, o.key, setting_value(it.x), it.mean, it.sd);
    rd.settings = {o.key + "=" + setting_value(it.x)};
    rd.provenance = {{"key", o.key},
                     {"value", setting_value(it.x)},
                     {"root_interpolated", setting_value(r.root)},
                     {"root_standard_error", setting_value(r.root_se)},
                     {"study", o.study},
                     {"metric", o.metric},
                     {"target", setting_value(o.target)},
                     {"mean_at_value", setting_value(it.mean)},
                     {"sd_at_value", setting_value(it.sd)},
                     {"seeds", std::to_string(o.seeds)},
                     {"size", o.size},
                     {"commit", commit},
                     {"report", "reports/calibration/report.md"}};
    study::write_reading(rd, o.reading_file);
  }
}

}  // namespace

Result calibrate(const Options& o) {
  if (!(o.lo < o.hi)) throw InputError(fmt::format("calibrate --bracket {},{}: expected lo < hi", o.lo, o.hi));
  if (o.seeds < 2) throw InputError(fmt::format("calibrate --seeds {}: expected >= 2 (the interval needs a scatter)", o.seeds));
  if (o.size != "smoke" && o.size != "full") throw InputError(fmt::format("calibrate --size {}: expected smoke or full", o.size));
  // the key and both ends must be settings a scene takes
  parse_scene_setting(o.key + "=" + setting_value(o.lo));
  parse_scene_setting(o.key + "=" + setting_value(o.hi));
  const auto t0 = std::chrono::steady_clock::now();
  Result r;
  Ctx c{&o, &r, {}};
  auto finish = [&]() {
    r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    write_outputs(o, r);
    return r;
  };
  // both ends first, as a bracketing solver needs them: they give the slope, so the root and
  // its uncertainty are known even when an end already meets the criterion
  const double flo = f_of(o.lo, &c);
  const double fhi = f_of(o.hi, &c);
  for (std::size_t k = 0; k < r.iterates.size(); ++k)
    if (meets(o, r.iterates[k]) &&
        (r.stopped_at < 0 || std::abs(r.iterates[k].mean - o.target) <
                                 std::abs(r.iterates[std::size_t(r.stopped_at)].mean - o.target))) {
      r.stopped_at = int(k);
      r.reason = fmt::format("the {} end of the bracket meets the criterion", k == 0 ? "lower" : "upper");
    }
  if (r.stopped_at >= 0) return finish();
  if (flo * fhi > 0) {
    r.reason = "the bracket does not hold the target";
    finish();
    throw InputError(fmt::format("calibrate: {} = {:.3f} at {} = {} and {:.3f} at {}: the target {} is not between "
                                 "them; widen --bracket (the iterates so far are in {}/report.md)",
                                 o.metric, flo + o.target, o.key, setting_value(o.lo), fhi + o.target,
                                 setting_value(o.hi), o.target, o.out));
  }
  gsl_set_error_handler_off();
  gsl_function F{&f_of, &c};
  gsl_root_fsolver* s = gsl_root_fsolver_alloc(gsl_root_fsolver_brent);
  gsl_root_fsolver_set(s, &F, o.lo, o.hi);  // both ends are cached: no new runs
  r.reason = fmt::format("{} evaluations after the bracket without meeting the criterion", o.max_iterations);
  int idle = 0;
  for (int k = 0; k < o.max_iterations; ++k) {
    const std::size_t before = r.iterates.size();
    if (gsl_root_fsolver_iterate(s) != GSL_SUCCESS) {
      r.reason = "the root finder stopped";
      break;
    }
    // at the resolution the solver may ask for a value already run: twice, and it is stuck
    idle = r.iterates.size() > before ? 0 : idle + 1;
    if (idle >= 2) {
      r.reason = "the root lies within the resolution of values already run";
      break;
    }
    if (r.iterates.size() > before && meets(o, r.iterates.back())) {
      r.stopped_at = int(r.iterates.size()) - 1;
      r.reason = "its interval holds the target and its mean is within the tolerance";
      break;
    }
    const double a = gsl_root_fsolver_x_lower(s), b = gsl_root_fsolver_x_upper(s);
    if (b - a < 1e-4 * std::max(1.0, std::abs(b))) {
      r.reason = "the bracket closed without an iterate meeting the criterion";
      break;
    }
  }
  gsl_root_fsolver_free(s);
  return finish();
}

}  // namespace dem2d::calibration
