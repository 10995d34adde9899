// dem2d verify [--case NAME] [--sweep] [--out DIR]
// Runs the verification cases at their default step (a table on stdout, exit 1 on a
// failure); with --sweep, over a ladder of steps, writing reports/verification/:
// summary.json, work-precision figure, observed orders, report.md.
#include "cli/commands.hpp"
#include "core/build_info.hpp"
#include "cli/threads_option.hpp"
#include "plot/pictures.hpp"
#include "verification/case.hpp"
#include "verification/stability_study.hpp"
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>
#include <nlohmann/json.hpp>
#include <fstream>
#include <map>

namespace dem2d::cli {

namespace {

struct VerifyArgs {
  int threads = 1;
  std::vector<std::string> cases;
  bool sweep = false;
  std::string out = std::string(DEM2D_SOURCE_DIR) + "/reports/verification";
  bool list = false;
  bool stability = false;
};

struct Row {
  std::string case_name;
  double factor;
  verify::Result r;
};

// null for a value that is not finite (JSON has no nan or inf)
nlohmann::ordered_json num(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nlohmann::ordered_json(); }

void write_summary(const std::string& dir, const std::vector<Row>& rows) {
  nlohmann::ordered_json cases = nlohmann::ordered_json::array();
  for (const auto& row : rows) {
    const auto& r = row.r;
    cases.push_back({{"case", row.case_name}, {"quantity", r.quantity}, {"dt", num(r.dt)}, {"dt_factor", num(row.factor)},
                     {"value", num(r.value)}, {"reference", num(r.reference)}, {"rel_error", num(r.error)},
                     {"tolerance", num(r.tolerance)}, {"wall_s", num(r.wall_s)}, {"pass", r.pass}});
  }
  std::ofstream js(dir + "/summary.json");
  js << nlohmann::ordered_json{{"cases", cases}}.dump(2) << "\n";
}

// Observed order p from the least-squares slope of log(error) against log(dt), per quantity,
// over the rows whose error is above round-off (1e-13).
std::map<std::string, double> observed_orders(const std::vector<Row>& rows) {
  std::map<std::string, std::vector<std::pair<double, double>>> pts;
  for (const auto& r : rows)
    if (r.r.error > 1e-13 && r.r.dt > 0) pts[r.case_name + "/" + r.r.quantity].push_back({std::log(r.r.dt), std::log(r.r.error)});
  std::map<std::string, double> out;
  for (auto& [k, v] : pts) {
    if (v.size() < 3) continue;
    double sx = 0, sy = 0, sxx = 0, sxy = 0;
    for (auto& [x, y] : v) { sx += x; sy += y; sxx += x * x; sxy += x * y; }
    const double n = double(v.size());
    const double den = n * sxx - sx * sx;
    if (den > 0) out[k] = (n * sxy - sx * sy) / den;
  }
  return out;
}

}  // namespace

void add_verify(CLI::App& app) {
  auto a = std::make_shared<VerifyArgs>();
  auto* sub = app.add_subcommand("verify", "run the verification suite (analytic cases); --sweep writes reports/verification/");
  sub->add_option("--case", a->cases, "run only these cases (names as in --list)");
  sub->add_flag("--sweep", a->sweep, "run each case over a ladder of time steps and write the report");
  sub->add_option("--out", a->out, "report folder for --sweep");
  sub->add_flag("--list", a->list, "list the cases");
  sub->add_flag("--stability", a->stability, "run the stability study (stiff and extreme cases) and write stability.md to --out");
  add_threads_option(sub, a->threads);
  sub->callback([a]() {
    apply_threads(a->threads);
    if (a->stability) {
      verify::write_stability_report(a->out);
      return;
    }
    if (a->list) {
      for (const auto& c : verify::all_cases()) fmt::print("{:34s} {}\n", c.name, c.description);
      return;
    }
    std::vector<const verify::Case*> todo;
    if (a->cases.empty()) for (const auto& c : verify::all_cases()) todo.push_back(&c);
    for (const auto& n : a->cases) {
      const auto* c = verify::find_case(n);
      if (!c) {
        std::string names;
        for (const auto& x : verify::all_cases()) names += " " + x.name;
        throw InputError(fmt::format("verify: no case named '{}'; the cases are:{}", n, names));
      }
      todo.push_back(c);
    }
    std::vector<Row> rows;
    int failed = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto* c : todo) {
      const std::vector<double> factors = a->sweep ? c->sweep_factors : std::vector<double>{1.0};
      for (double f : factors) {
        verify::Options opt;
        opt.dt_factor = f;
        const auto tc = std::chrono::steady_clock::now();
        auto res = c->run(opt);
        const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - tc).count();
        int nfail = 0;
        for (auto& r : res) {
          rows.push_back({c->name, f, r});
          // a sweep runs steps coarser than the default: only the default must pass
          if (!r.pass && f == 1.0) ++nfail;
        }
        failed += nfail;
        fmt::print("{:34s} dt x {:<5g} {:3d} checks, {} failed, {:.2f} s\n", c->name, f, res.size(), nfail, el);
        if (!a->sweep)
          for (const auto& r : res)
            fmt::print("    {:4s} {:44s} value {:<13.6g} ref {:<13.6g} err {:<10.3g} tol {:<8.3g} ({:.3f} s)\n",
                       r.pass ? "ok" : "FAIL", r.quantity, r.value, r.reference, r.error, r.tolerance, r.wall_s);
      }
    }
    const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fmt::print("verification: {} rows, {} failed at the default step, {:.1f} s\n", rows.size(), failed, total);
    if (a->sweep) {
      std::filesystem::create_directories(a->out);
      write_summary(a->out, rows);
      const auto orders = observed_orders(rows);
      // work-precision: per case, median error over its quantities against total wall time, per factor
      std::vector<plot::Line> lines;
      std::map<std::string, std::map<double, std::pair<double, std::vector<double>>>> agg;
      for (const auto& r : rows) {
        auto& cell = agg[r.case_name][r.factor];
        cell.first = std::max(cell.first, r.r.wall_s);  // every row of a run carries that run's time
        if (r.r.error > 0) cell.second.push_back(r.r.error);
      }
      for (auto& [cn, byf] : agg) {
        plot::Line l;
        l.title = cn;
        l.style = "linespoints";
        for (auto& [f, cell] : byf) {
          if (cell.second.empty()) continue;
          std::sort(cell.second.begin(), cell.second.end());
          l.x.push_back(std::max(cell.first, 1e-4));
          l.y.push_back(cell.second[cell.second.size() / 2]);
        }
        if (l.x.size() >= 2) lines.push_back(l);
      }
      if (!lines.empty())
        plot::plot_lines(lines, "wall time of the case [s]", "median error over the case's quantities",
                         a->out + "/work_precision.png", true, true, "Verification: error against run time");
      std::ofstream md(a->out + "/report.md");
      md << "# Verification report\n\n";
      md << fmt::format("Generated by `dem2d verify --sweep` (commit {}), {} rows, total run time {:.1f} s on {}.\n\n",
                        build_commit(), rows.size(), total, "this machine");
      md << "Each case runs at a ladder of time steps (factors of its default step). A row passes when its error is "
            "within the stated tolerance; only the default step (factor 1) is required to pass. The errors are "
            "relative (|ours - reference| / |reference|) unless the reference is 0, where they are absolute.\n\n";
      md << "![work-precision](work_precision.png)\n\n";
      for (const auto* c : todo) {
        md << fmt::format("## {}\n\n{}\n\nReference: {}.\n\n", c->name, c->description, c->reference);
        md << "| quantity | dt factor | dt [s] | ours | reference | error | tolerance | wall [s] | pass |\n|---|---|---|---|---|---|---|---|---|\n";
        for (const auto& r : rows)
          if (r.case_name == c->name)
            md << fmt::format("| {} | {:g} | {:.3g} | {:.6g} | {:.6g} | {:.2e} | {:.1e} | {:.3f} | {} |\n", r.r.quantity,
                              r.factor, r.r.dt, r.r.value, r.r.reference, r.r.error, r.r.tolerance, r.r.wall_s,
                              r.r.pass ? "yes" : (r.factor == 1.0 ? "**NO**" : "no"));
        md << "\n";
        bool any = false;
        for (const auto& [k, p] : orders)
          if (k.rfind(c->name + "/", 0) == 0) {
            if (!any) md << "Observed order of convergence (slope of log error against log dt):\n\n";
            any = true;
            md << fmt::format("- {}: {:.2f}\n", k.substr(c->name.size() + 1), p);
          }
        md << "\n";
      }
      fmt::print("report written to {}\n", a->out);
    }
    if (failed) throw std::runtime_error(fmt::format("{} verification check(s) failed", failed));
  });
}

}  // namespace dem2d::cli
