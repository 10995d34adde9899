#include "validation/audit/audit_run.hpp"

#include "core/types.hpp"
#include "validation/audit/audit_report.hpp"
#include "validation/audit/band_rules.hpp"
#include "validation/audit/curve_file.hpp"
#include "validation/study/commit_stamp.hpp"
#include "validation/study/json_file.hpp"
#include "validation/study/job_pool.hpp"
#include "verification/case.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <memory>
#include <unistd.h>

namespace dem2d::audit {

using study::Json;
using study::string_or;

namespace fs = std::filesystem;

bool AuditResult::failed() const {
  for (const auto& r : rows)
    if (is_failure(r.verdict)) return true;
  for (const auto& s : scopes)
    if (!s.error.empty()) return true;
  return false;
}

int AuditResult::count(Verdict v) const {
  int n = 0;
  for (const auto& r : rows) n += r.verdict == v;
  return n;
}

namespace {

std::string utc_now() {
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return date;
}


// The committer date of a commit of the source tree ("" when git or the commit is not there).
std::string commit_date(std::string commit) {
  if (const auto p = commit.find('+'); p != std::string::npos) commit.resize(p);
  if (commit.empty() || commit.find_first_not_of("0123456789abcdef") != std::string::npos) return "";
  return study::run_output("git -C '" + std::string(DEM2D_SOURCE_DIR) + "' show -s --format=%cI " + commit + " 2>/dev/null");
}

std::string study_names() {
  std::string s;
  for (const auto& st : study::registry()) s += (s.empty() ? "" : ", ") + st.name;
  return s;
}

void say(const AuditOptions& o, const std::string& line) {
  if (o.progress) fmt::print(stderr, "audit: {}\n", line);
}

// A temporary folder for the studies' runs, removed at the end.
struct TempDir {
  std::string path;
  TempDir() {
    path = (fs::temp_directory_path() / fmt::format("dem2d_audit_{}_{}", getpid(), std::time(nullptr))).string();
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
};

ScopeRun run_verification(const AuditOptions& o, const ScenePatchPtr& patch) {
  ScopeRun s;
  s.scope = "verification";
  s.commit = study::source_commit();
  std::vector<const verify::Case*> todo;
  for (const auto& c : verify::all_cases()) todo.push_back(&c);
  say(o, fmt::format("verification: {} cases at their default step, {} at once", todo.size(), o.jobs));
  const auto t0 = std::chrono::steady_clock::now();
  if (patch) patch->reset_usage();
  try {
    const auto res = study::run_pool<std::vector<verify::Result>>(
        todo, o.jobs, [](const verify::Case*) { return 1; },
        [&](const verify::Case* c) {
          verify::Options opt;
          opt.dt_factor = 1.0;
          opt.patch = patch;
          return c->run(opt);
        });
    for (std::size_t k = 0; k < todo.size(); ++k) {
      std::map<std::string, int> seen;
      for (const auto& r : res[k]) {
        Quantity q = verification_quantity(todo[k]->name, r);
        const int n = ++seen[q.name];
        if (n > 1) q.name += fmt::format("#{}", n);
        s.now.push_back(std::move(q));
      }
    }
  } catch (const std::exception& e) {
    s.error = e.what();
  }
  if (patch) s.use = patch->usage();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

ScopeRun run_one_study(const AuditOptions& o, const study::Study& st, const std::string& runs,
                       const ScenePatchPtr& patch) {
  ScopeRun s;
  s.scope = st.name;
  s.study = &st;
  s.run_dir = runs + "/" + st.name;
  study::Options so;
  so.size = o.size;
  so.jobs = o.jobs;
  so.out = s.run_dir;
  so.progress = o.progress;
  so.reading = o.reading;
  so.settings = o.reading_settings;
  so.settings.insert(so.settings.end(), o.sets.begin(), o.sets.end());
  so.patch = patch;
  say(o, fmt::format("study {} at {} size, {} run(s) at once, into {}", st.name, o.size, o.jobs, s.run_dir));
  if (patch) patch->reset_usage();
  const auto t0 = std::chrono::steady_clock::now();
  try {
    const study::Report r = study::run_study(st, so);
    s.commit = r.commit;
    s.now = study_quantities(r.metrics);
    for (const auto& c : r.checks)
      if (c.asserted && !c.pass) s.failed_checks.push_back(c.name);
  } catch (const std::exception& e) {
    s.error = e.what();
    s.commit = study::source_commit();
  }
  if (patch) s.use = patch->usage();
  s.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

void write_scope_baseline(const AuditOptions& o, const ScopeRun& s, const Baseline* old) {
  Baseline b;
  b.scope = s.scope;
  b.size = s.study ? o.size : "default";
  b.commit = s.commit;
  b.date = utc_now();
  b.arch = build_arch();
  if (!o.from.empty()) {
    // Values a study computed earlier. Of this source tree: its build is this one, its date the
    // summary's; of another commit: that commit's date, and the build is not in the summary.
    auto base_of = [](const std::string& c) { return c.substr(0, c.find('+')); };
    if (base_of(s.commit) == base_of(study::source_commit())) {
      std::error_code ec;
      const auto t = fs::last_write_time(s.run_dir + "/summary.json", ec);
      if (!ec) {
        const auto sys = std::chrono::time_point_cast<std::chrono::system_clock::duration>(
            t - fs::file_time_type::clock::now() + std::chrono::system_clock::now());
        const std::time_t tt = std::chrono::system_clock::to_time_t(sys);
        char date[32];
        std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&tt));
        b.date = date;
      }
    } else {
      const std::string d = commit_date(s.commit);
      if (!d.empty()) b.date = d;
      b.arch = "not recorded (read from the study's summary.json)";
    }
  }
  b.why = o.why;
  if (old) {
    b.history.push_back({old->date, old->commit, old->why});
    b.history.insert(b.history.end(), old->history.begin(), old->history.end());
  }
  b.quantities = s.now;
  for (auto& q : b.quantities) {
    q.pass = true;
    // a rerun of one sample keeps the ensemble's spread of the baseline it replaces, until the
    // ensemble is run again (--from its folder)
    if (const Quantity* p = old ? old->find(q.name) : nullptr; p && p->band_kind == "ensemble_sd" && q.band_kind != "ensemble_sd")
      q = ensemble_quantity(q, p->sd, p->samples, fmt::format("carried from the baseline of {}", old->commit));
  }
  const std::string path = baseline_path(o.against, s.scope, b.size);
  write_baseline(b, path);
  std::size_t curves = 0;
  if (s.study && !s.study->overlay.empty()) {
    const std::string dir = curves_dir(o.against, s.scope, o.size);
    std::error_code ec;
    fs::remove_all(dir, ec);
    for (const auto& ov : s.study->overlay) {
      try {
        write_figure(read_figure(s.run_dir, ov.figure, ov.series), dir);
        ++curves;
      } catch (const InputError& e) {  // the numbers are written; a figure's curves are not worth losing them
        say(o, fmt::format("{}: curves of {} not stored: {}", s.scope, ov.figure, e.what()));
      }
    }
  }
  say(o, fmt::format("wrote {} ({} quantities{})", path, b.quantities.size(),
                     curves ? fmt::format(", {} figure(s) of curves", curves) : ""));
}

}  // namespace

namespace {

std::vector<study::Metric> summary_metrics(const Json& j, const std::string& path) {
  std::vector<study::Metric> ms;
  for (const Json& m : study::array_of(j, "metrics", path)) {
    study::Metric x;
    x.name = study::string_of(m, "name", path);
    x.value = study::number_of(m, "value", path);
    x.unit = string_or(m, "unit", "");
    x.note = string_or(m, "note", "");
    ms.push_back(x);
  }
  return ms;
}

}  // namespace

// The outputs of an earlier `dem2d reproduce` (--from): FROM/<study>/, or FROM itself when it
// is that study's folder. An ensemble's folder (`--seeds K`, validation/study/ensemble.hpp)
// gives the first sample's values (the sample a plain run makes and the audit reruns) with its
// paired bands, widened to the ensemble's (band_rules.hpp) by each metric's seed-to-seed sd.
ScopeRun read_study_outputs(const AuditOptions& o, const study::Study& st) {
  ScopeRun s;
  s.scope = st.name;
  s.study = &st;
  s.run_dir = o.from + "/" + st.name;
  if (!fs::exists(s.run_dir + "/summary.json") && fs::exists(o.from + "/summary.json") &&
      string_or(study::read_json_file(o.from + "/summary.json"), "study", "") == st.name)
    s.run_dir = o.from;
  std::string path = s.run_dir + "/summary.json";
  if (!fs::exists(path)) throw InputError(fmt::format("audit --from {}: no {}; run `dem2d reproduce {} --size {} --out {}` first",
                                                      o.from, path, st.name, o.size, s.run_dir));
  Json j = study::read_json_file(path);
  const std::string size = study::string_of(j, "size", path);
  if (size != o.size)
    throw InputError(fmt::format("audit --from {}: {} is of size {}; expected {} (--size)", o.from, path, size, o.size));
  // an ensemble: the spread of each metric, then the first sample's own outputs
  std::map<std::string, std::pair<double, int>> spread;
  std::string ensemble;
  if (const Json* runs = study::member(j, "runs"); runs && study::number_or(j, "samples", 1) >= 2) {
    for (const Json& m : study::array_of(j, "metrics", path))
      spread[study::string_of(m, "name", path)] = {study::number_or(m, "sd", study::no_value), int(study::number_or(m, "n", 0))};
    const std::string first = runs->is_array() && !runs->empty() ? study::as_string(runs->front()) : "";
    const std::string folder = s.run_dir + "/" + first.substr(first.find('/') + 1);
    if (first.empty() || !fs::exists(folder + "/summary.json"))
      throw InputError(fmt::format("audit --from {}: the ensemble in {} names its first run '{}' but {}/summary.json "
                                   "is not there", o.from, s.run_dir, first, folder));
    ensemble = fmt::format("dem2d reproduce {} --size {} --seeds {}, at {}", st.name, size,
                           int(study::number_or(j, "seeds", 0)), string_or(j, "commit", "unknown"));
    s.run_dir = folder;
    path = folder + "/summary.json";
    j = study::read_json_file(path);
  }
  s.commit = string_or(j, "commit", "unknown");
  s.wall_s = study::number_or(j, "wall_s", 0);
  auto is_true = [](const Json* v) { return v->is_boolean() && v->get<bool>(); };
  if (const Json* cs = study::member(j, "checks"); cs && cs->is_array())
    for (const Json& c : *cs) {
      const Json* pass = study::member(c, "pass");
      const Json* asserted = study::member(c, "asserted");
      if (pass && !is_true(pass) && (!asserted || is_true(asserted))) s.failed_checks.push_back(string_or(c, "name", "?"));
    }
  s.now = study_quantities(summary_metrics(j, path));
  if (!ensemble.empty())
    for (auto& q : s.now)
      if (const auto it = spread.find(q.name); it != spread.end())
        q = ensemble_quantity(q, it->second.first, it->second.second, ensemble);
  return s;
}

std::string setting_notes(const ScopeRun& s) {
  std::string o;
  for (const auto& u : s.use) {
    if (u.matched == 0)
      o += fmt::format("--set {}: no scene of {} has what it names; it changed nothing there\n", u.text, s.scope);
    else if (u.changed == 0)
      o += fmt::format("--set {}: every scene of {} already had that value\n", u.text, s.scope);
  }
  return o;
}

AuditResult run_audit(const AuditOptions& o) {
  if (o.size != "smoke" && o.size != "full")
    throw InputError(fmt::format("audit: --size {}; expected smoke or full", o.size));
  if (o.jobs < 1) throw InputError(fmt::format("audit: --jobs {}; expected a whole number >= 1", o.jobs));
  if (o.update && o.why.empty())
    throw InputError("audit --update: give --why \"TEXT\" (the reason is stored with the new baselines)");
  if (!o.update && !o.why.empty()) throw InputError("audit: --why goes with --update");
  if (o.update && !o.sets.empty())
    throw InputError("audit --update with --set: the baselines are of the model as built; commit the change and update "
                     "without --set");
  if (!o.from.empty() && !o.sets.empty())
    throw InputError("audit --from with --set: the outputs in --from were computed already; run without --from");
  if (!o.from.empty() && !fs::is_directory(o.from))
    throw InputError(fmt::format("audit --from {}: no such folder", o.from));
  std::vector<std::string> setting_texts = o.reading_settings;
  setting_texts.insert(setting_texts.end(), o.sets.begin(), o.sets.end());
  // parsed once (a bad key fails here, before anything runs) and carried to every scene
  const ScenePatchPtr patch = setting_texts.empty() ? nullptr : ScenePatch::from_texts(setting_texts);
  if (!o.update && !fs::is_directory(o.against))
    throw InputError(fmt::format("audit --against {}: no such folder of baselines", o.against));
  std::vector<const study::Study*> studies;
  if (o.studies.empty()) {
    for (const auto& s : study::registry()) studies.push_back(&s);
  } else {
    for (const auto& n : o.studies) {
      if (n == "none") continue;
      const study::Study* s = study::find_study(n);
      if (!s) throw InputError(fmt::format("audit --studies: no study named '{}'; the studies are: {} (or none)", n, study_names()));
      studies.push_back(s);
    }
  }

  AuditResult res;
  {
    std::unique_ptr<TempDir> tmp;
    std::string runs = o.runs;
    if (o.from.empty() && runs.empty() && !studies.empty()) {
      tmp = std::make_unique<TempDir>();
      runs = tmp->path;
    }
    if (o.verification) res.scopes.push_back(run_verification(o, patch));
    for (const study::Study* st : studies)
      res.scopes.push_back(o.from.empty() ? run_one_study(o, *st, runs, patch) : read_study_outputs(o, *st));

    for (auto& s : res.scopes) {
      const std::string path = baseline_path(o.against, s.scope, s.study ? o.size : "default");
      std::unique_ptr<Baseline> base;
      if (fs::exists(path)) {
        base = std::make_unique<Baseline>(read_baseline(path));
        s.has_baseline = true;
        s.baseline_arch = base->arch;
        s.baseline_commit = base->commit;
        s.baseline_date = base->date;
        s.baseline_why = base->why;
      }
      auto rows = compare(s.scope, base.get(), s.now);
      res.rows.insert(res.rows.end(), rows.begin(), rows.end());
      if (o.update) {
        if (!s.error.empty())
          say(o, fmt::format("{} stopped, its baseline is left as it was: {}", s.scope, s.error));
        else
          write_scope_baseline(o, s, base.get());
      }
    }
    sort_rows(res.rows);
    // the overlays read the runs' figure data: written before the temporary runs go
    if (!o.report.empty()) write_audit_report(o, res);
  }
  return res;
}

}  // namespace dem2d::audit
