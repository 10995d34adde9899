#include "validation/study/study.hpp"

#include "core/types.hpp"
#include "validation/study/commit_stamp.hpp"
#include "validation/study/progress.hpp"
#include "validation/study/report_writer.hpp"

#include <fmt/format.h>

#include <chrono>
#include <filesystem>

namespace dem2d::study {

std::string Options::reading_label() const {
  std::string s;
  for (const auto& x : settings) s += (s.empty() ? "" : ", ") + x;
  return s.empty() ? reading : fmt::format("{} ({})", reading, s);
}

const Study* find_study(const std::string& name) {
  for (const auto& s : registry())
    if (s.name == name) return &s;
  return nullptr;
}

Report run_study(const Study& s, const Options& o) {
  const std::string who = "reproduce " + s.name;
  if (o.size != "smoke" && o.size != "full")
    throw InputError(fmt::format("{}: --size {}; expected smoke or full", who, o.size));
  if (o.jobs < 1) throw InputError(fmt::format("{}: --jobs {}; expected >= 1", who, o.jobs));
  if (o.out.empty()) throw InputError(fmt::format("{}: no output folder given", who));
  std::filesystem::create_directories(o.out);
  const auto t0 = std::chrono::steady_clock::now();
  const std::string commit = source_commit();  // before the run: the tree the run was built from
  Options run_opt = o;
  if (!run_opt.patch && !run_opt.settings.empty()) run_opt.patch = ScenePatch::from_texts(run_opt.settings);
  Report r = s.run(run_opt);
  r.study = s.name;
  r.size = o.size;
  r.commit = commit;
  r.threads = o.jobs;
  r.reading = o.reading;
  r.settings = o.settings;
  r.headline_only = o.headline_only;
  if (s.draw) s.draw(o, r);
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_summary(r, o.out + "/summary.json");
  write_report_md(r, o.out + "/report.md");
  write_items_tsv(r, o.out + "/items.tsv");
  for (const auto& c : r.checks)
    say(o, fmt::format("{} {}{}: {}", c.pass ? "ok  " : "FAIL", c.name, c.asserted ? "" : " (reported)", c.detail));
  say(o, fmt::format("{}: {} in {}; report in {}", s.name, r.passed() ? "checks pass" : "a check FAILED",
                     format_duration(r.wall_s), o.out));
  return r;
}

}  // namespace dem2d::study
