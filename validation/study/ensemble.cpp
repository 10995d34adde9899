#include "validation/study/ensemble.hpp"

#include "core/types.hpp"
#include "validation/study/band_figure.hpp"
#include "validation/study/ensemble_stats.hpp"
#include "validation/study/json_file.hpp"
#include "validation/study/report_writer.hpp"
#include "validation/study/summary_reader.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <set>

namespace dem2d::study {

namespace {

namespace fs = std::filesystem;

struct MetricSpread {
  Metric first;  // name, thesis, unit, note of the first run
  std::vector<double> values;
  Spread s;
};

std::string pm(const Spread& s, int precision = 4) {
  if (s.n < 2) return md_number(s.mean, precision);
  return fmt::format("{} +- {}", md_number(s.mean, precision), md_number(s.sd, 2));
}

std::string interval(const Spread& s) {
  return s.n < 2 ? "-" : fmt::format("[{}, {}]", md_number(s.lo, 4), md_number(s.hi, 4));
}

// Where the thesis's number falls: inside the 95 % interval of our mean, or how many of our
// sample-to-sample sd away.
std::string thesis_against(const MetricSpread& m) {
  if (!std::isfinite(m.first.thesis) || m.s.n < 2) return "-";
  if (!(m.s.sd > 0)) return "the same in every sample (no spread)";
  if (m.first.thesis >= m.s.lo && m.first.thesis <= m.s.hi) return "inside";
  return fmt::format("outside ({:+.1f} sd)", (m.first.thesis - m.s.mean) / m.s.sd);
}

std::string first_line(const std::string& path) {
  std::ifstream f(path);
  std::string l;
  std::getline(f, l);
  return l;
}

}  // namespace

Assembly assemble(const Study& study, const std::vector<RunSpec>& plan, const std::string& out,
                  const std::string& reading) {
  Assembly a;
  std::vector<const RunSpec*> runs;
  for (const auto& r : plan) {
    if (run_present(r)) {
      a.present.push_back(r.id);
      runs.push_back(&r);
    } else {
      a.missing.push_back(r.id);
    }
  }
  if (runs.empty())
    throw InputError(fmt::format("reproduce {} --assemble: none of the {} run(s) of the plan is complete in {} "
                                 "(run them with --run ID, or without --assemble)",
                                 study.name, plan.size(), out));
  std::vector<Report> reps;
  for (const RunSpec* r : runs) reps.push_back(read_summary(r->out + "/summary.json"));
  a.pass = true;
  for (const auto& r : reps) a.pass = a.pass && r.passed();
  if (plan.size() == 1) return a;  // one run: its outputs are the study's

  fs::create_directories(out);
  const std::size_t n = reps.size();
  const Report& r0 = reps.front();
  std::set<std::string> commits;
  double wall = 0;
  std::size_t grains = 0;
  for (const auto& r : reps) {
    commits.insert(r.commit);
    wall += std::isfinite(r.wall_s) ? r.wall_s : 0;
    grains = std::max(grains, r.grains);
  }
  std::string commit;
  for (const auto& c : commits) commit += (commit.empty() ? "" : ", ") + c;

  // metrics, in the first run's order, then any that only later runs have
  std::vector<MetricSpread> ms;
  auto index_of = [&](const std::string& name) -> int {
    for (std::size_t k = 0; k < ms.size(); ++k)
      if (ms[k].first.name == name) return int(k);
    return -1;
  };
  for (const auto& r : reps)
    for (const auto& m : r.metrics)
      if (index_of(m.name) < 0) ms.push_back({m, {}, {}});
  for (auto& m : ms) {
    for (const auto& r : reps) m.values.push_back(metric_value(r.metrics, m.first.name));
    m.s = spread_of(m.values);
  }

  // checks: pass in every sample
  std::vector<Check> checks;
  for (const auto& c0 : r0.checks) {
    int passed = 0, seen = 0;
    std::string failed;
    for (std::size_t k = 0; k < n; ++k)
      for (const auto& c : reps[k].checks)
        if (c.name == c0.name) {
          ++seen;
          if (c.pass) ++passed;
          else failed += (failed.empty() ? "" : ", ") + a.present[k];
        }
    checks.push_back({c0.name, passed == int(n),
                      fmt::format("passes in {} of {} samples{}", passed, n,
                                  failed.empty() ? "" : " (fails in " + failed + ")"),
                      c0.asserted});
  }

  // figures: a band where the figure is a plot_lines one, else the first run's
  std::vector<std::string> folders;
  for (const RunSpec* r : runs) folders.push_back(r->out);
  const std::string first_rel = fs::relative(runs.front()->out, out).string();
  std::vector<Item> items;
  std::set<std::string> drawn;
  for (const auto& i0 : r0.items) {
    Item it = i0;
    const std::string stem = i0.file.size() > 4 && i0.file.substr(i0.file.size() - 4) == ".png"
                                 ? i0.file.substr(0, i0.file.size() - 4) : "";
    bool band = drawn.count(stem) > 0;
    if (!band && !stem.empty()) band = draw_band_figure(folders, stem, out);
    if (band) drawn.insert(stem);
    else it.file = first_rel + "/" + i0.file;
    int reproduced = 0, as_drawn = 0;
    for (const auto& r : reps)
      for (const auto& i : r.items)
        if (i.id == i0.id && i.file == i0.file) {
          if (i.status == "reproduced") ++reproduced;
          if (i.status == "drawn") ++as_drawn;
        }
    it.status = reproduced == int(n) ? "reproduced" : as_drawn == int(n) ? "drawn" : "differs";
    std::string note = fmt::format("reproduced in {} of {} samples", reproduced, n);
    const int mi = index_of(i0.metric);
    if (mi >= 0 && std::isfinite(ms[mi].first.thesis) && ms[mi].s.n >= 2)
      note += fmt::format("; {} = {} {}, 95 % interval {}, thesis {} {}", i0.metric, pm(ms[mi].s), ms[mi].first.unit,
                          interval(ms[mi].s), md_number(ms[mi].first.thesis, 4), thesis_against(ms[mi]));
    if (as_drawn == int(n)) note = band ? "mean +- sd over the samples" : "as drawn in the first sample";
    it.note = note;
    items.push_back(it);
  }

  // summary.json: report_writer's schema, value = mean, with the spread; the mean, the spread
  // and the samples' values with six significant digits
  {
    Json j = Json::object();
    j["study"] = study.name;
    j["size"] = r0.size;
    j["grains"] = grains;
    j["wall_s"] = six_digits(wall);
    j["threads"] = r0.threads;
    j["commit"] = commit;
    j["reading"] = reading != "thesis" ? reading : r0.reading;
    j["settings"] = r0.settings;
    j["headline_only"] = r0.headline_only;
    j["seeds"] = plan.size();
    j["samples"] = n;
    j["runs"] = a.present;
    j["missing"] = a.missing;
    Json metrics = Json::array(), checks_j = Json::array(), items_j = Json::array();
    for (const auto& m : ms) {
      Json vals = Json::array();
      for (double v : m.values) vals.push_back(six_digits(v));
      metrics.push_back(Json::object({{"name", m.first.name},
                                      {"value", six_digits(m.s.mean)},
                                      {"thesis", six_digits(m.first.thesis)},
                                      {"unit", m.first.unit},
                                      {"note", m.first.note},
                                      {"sd", six_digits(m.s.sd)},
                                      {"ci95", Json::array({six_digits(m.s.lo), six_digits(m.s.hi)})},
                                      {"n", m.s.n},
                                      {"values", std::move(vals)}}));
    }
    for (const auto& c : checks)
      checks_j.push_back(Json::object({{"name", c.name}, {"pass", c.pass}, {"asserted", c.asserted}, {"detail", c.detail}}));
    for (const auto& i : items)
      items_j.push_back(Json::object({{"id", i.id}, {"file", i.file}, {"metric", i.metric}, {"status", i.status},
                                      {"note", i.note}}));
    j["metrics"] = std::move(metrics);
    j["checks"] = std::move(checks_j);
    j["items"] = std::move(items_j);
    j["pass"] = a.pass;
    write_json_file(j, out + "/summary.json");
  }

  // items.tsv: the index rows, at the mean
  Report ir = r0;
  ir.commit = commit;
  ir.wall_s = wall;
  ir.items = items;
  ir.metrics.clear();
  for (const auto& m : ms) ir.metrics.push_back({m.first.name, m.s.mean, m.first.thesis, m.first.unit, m.first.note});
  write_items_tsv(ir, out + "/items.tsv");

  // report.md
  fmt::memory_buffer b;
  auto o = std::back_inserter(b);
  std::string title = first_line(runs.front()->out + "/report.md");
  if (title.rfind("# ", 0) != 0) title = "# " + study.name;
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  fmt::format_to(o, "{}: ensemble of {} samples\n\n", title, n);
  fmt::format_to(o,
                 "Assembled by `dem2d reproduce {} --size {} --seeds {} --assemble` on {} from {} run(s) at commit "
                 "`{}`: the study run once per sample seed 1..{}, each sample prepared by the same recipe with its "
                 "own seed (grain sizes and placement), every other input the same. Run time of the runs together "
                 "**{}**. Each sample's own report (set-up, the readings taken where the thesis is silent, "
                 "discussion) is in its folder: ",
                 study.name, r0.size, plan.size(), date, n, commit, plan.size(), format_duration(wall));
  for (std::size_t k = 0; k < n; ++k) {
    const std::string rel = fs::relative(runs[k]->out, out).string();
    fmt::format_to(o, "{}[{}]({}/report.md)", k ? ", " : "", rel, rel);
  }
  fmt::format_to(o, ".\n\n");
  fmt::format_to(o, "{}", reading_line(reading != "thesis" ? reading : r0.reading, r0.settings, r0.reading));
  if (r0.headline_only)
    fmt::format_to(o, "**Headline runs only** (a calibration iterate): the readings and checks were not run.\n\n");
  if (!a.missing.empty()) {
    fmt::format_to(o, "**Missing runs** (not complete when this was assembled; the numbers below leave them out): ");
    for (std::size_t k = 0; k < a.missing.size(); ++k) fmt::format_to(o, "{}`{}`", k ? ", " : "", a.missing[k]);
    fmt::format_to(o, ".\n\n");
  }
  fmt::format_to(o,
                 "A number below is the mean over the samples +- the sample standard deviation (n - 1); the 95 % "
                 "interval is that of the mean, mean +- t(0.975, n - 1) sd / sqrt(n). \"inside\" says the thesis's "
                 "number lies in it; otherwise the distance from our mean in sample sd. The sd is the scatter of "
                 "one sample; a difference from the thesis larger than a few sd is not scatter.\n\n");
  bool any = false;
  for (const auto& m : ms) any = any || std::isfinite(m.first.thesis);
  if (any) {
    fmt::format_to(o, "## Every number against the thesis\n\n| quantity | ours, mean +- sd | 95 % interval | thesis | "
                      "thesis against the interval | unit | samples |\n|---|---|---|---|---|---|---|\n");
    for (const auto& m : ms)
      if (std::isfinite(m.first.thesis))
        fmt::format_to(o, "| {} | {} | {} | {} | {} | {} | {} |\n", m.first.name, pm(m.s), interval(m.s),
                       md_number(m.first.thesis, 4), thesis_against(m), m.first.unit, m.s.n);
    fmt::format_to(o, "\n");
  }
  fmt::format_to(o, "## Checks\n\nA check passes when it passes in every sample.\n\n");
  for (const auto& c : checks)
    fmt::format_to(o, "- {} **{}**{}: {}\n", c.pass ? "pass" : "FAIL", c.name, c.asserted ? "" : " (reported only)",
                   c.detail);
  fmt::format_to(o, "\n");
  if (!items.empty()) {
    fmt::format_to(o, "## The thesis's figures and tables here\n\nA figure drawn from curves shows the mean curve with "
                      "a band of +- one sd over the samples (curves interpolated onto the first sample's points, "
                      "over the range every sample covers); the others are those of the first sample.\n\n"
                      "| thesis | ours | status |\n|---|---|---|\n");
    for (const auto& i : items)
      fmt::format_to(o, "| {} | [{}]({}) | {}{} |\n", i.id, i.file, i.file, i.status,
                     i.note.empty() ? "" : ": " + i.note);
    fmt::format_to(o, "\n");
  }
  fmt::format_to(o, "## Other metrics\n\n| quantity | mean +- sd | 95 % interval | unit | samples |\n"
                    "|---|---|---|---|---|\n");
  for (const auto& m : ms)
    if (!std::isfinite(m.first.thesis))
      fmt::format_to(o, "| {} | {} | {} | {} | {} |\n", m.first.name, pm(m.s), interval(m.s), m.first.unit, m.s.n);
  fmt::format_to(o, "\n");
  {
    std::ofstream f(out + "/report.md");
    if (!f) throw InputError(fmt::format("cannot write '{}'", out + "/report.md"));
    f << fmt::to_string(b);
  }

  return a;
}

}  // namespace dem2d::study
