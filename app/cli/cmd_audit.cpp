// dem2d audit [--size smoke|full] [--jobs N] [--set KEY=VALUE ...] [--studies a,b] [--against DIR]
//             [--report DIR] [--runs DIR] [--from DIR] [--skip-verification] [--update --why TEXT]
// Reruns the verification suite and the studies with this build (and the settings), compares
// every quantity with its stored baseline (data/baselines/) and prints one table sorted by
// |change| / band; writes reports/audit/report.md with the table and the curves overlaid.
// Exit 0 when nothing moved beyond its band, 1 otherwise, 2 on a usage error.
#include "cli/commands.hpp"
#include "core/types.hpp"
#include "validation/audit/audit_run.hpp"
#include "validation/audit/comparison.hpp"
#include "validation/study/reading.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

namespace dem2d::cli {

namespace {
struct AuditArgs {
  audit::AuditOptions o;
  bool quiet = false;
  bool skip_verification = false;
};
// A path under the working folder relative to it, any other as given.
std::string shown_path(const std::string& p) {
  const std::string rel = std::filesystem::proximate(p).string();
  return rel.rfind("..", 0) == 0 ? p : rel;
}
}  // namespace

void add_audit(CLI::App& app) {
  auto a = std::make_shared<AuditArgs>();
  a->o.against = std::string(DEM2D_SOURCE_DIR) + "/data/baselines";
  a->o.report = std::string(DEM2D_SOURCE_DIR) + "/reports/audit";
  auto* sub = app.add_subcommand(
      "audit", "rerun the verification suite and the studies, compare every result with its stored baseline "
               "(data/baselines/), print what moved beyond its band; exit 1 if anything did");
  sub->add_option("--size", a->o.size, "the studies' size: smoke (what CI runs) or full")->capture_default_str();
  sub->add_option("--jobs", a->o.jobs, "runs at once (each on one thread)")->capture_default_str();
  sub->add_option("--set", a->o.sets,
                  "change every scene the cases and studies build, e.g. --set model.rolling=none, "
                  "--set materials.sand.mu_k=0.45, --set 'materials.*.psi=0' (keys: docs/running.md)");
  sub->add_option("--reading", a->o.reading,
                  "the reading of the model (data/readings/NAME.toml); a reading other than thesis is compared with "
                  "its own baselines, data/baselines/readings/NAME/ (unless --against is given)")
      ->capture_default_str();
  sub->add_option("--studies", a->o.studies, "only these studies (comma-separated; none: only the verification suite)")
      ->delimiter(',');
  sub->add_option("--against", a->o.against, "the baselines' folder")->capture_default_str();
  sub->add_option("--report", a->o.report, "where report.md and its figures go")->capture_default_str();
  sub->add_option("--runs", a->o.runs, "keep the studies' outputs in this folder (default: a temporary one, removed)");
  sub->add_option("--from", a->o.from,
                  "audit the studies' outputs already in this folder (as `dem2d reproduce all --out DIR` writes "
                  "them) instead of running them");
  sub->add_flag("--skip-verification", a->skip_verification, "do not run the verification suite");
  sub->add_flag("--update", a->o.update, "write the baselines from this run (needs --why)");
  sub->add_option("--why", a->o.why, "with --update: why the baselines change; stored with them");
  sub->add_flag("--quiet", a->quiet, "no progress lines");
  sub->callback([a, sub]() {
    audit::AuditOptions o = a->o;
    const study::Reading reading = study::load_reading(o.reading);
    o.reading = reading.name;
    o.reading_settings = reading.settings;
    if (reading.name != "thesis" && sub->count("--against") == 0)
      o.against = std::string(DEM2D_SOURCE_DIR) + "/data/baselines/readings/" + reading.name;
    o.progress = !a->quiet;
    o.verification = !a->skip_verification;
    o.command_line = "dem2d audit --size " + o.size;
    if (o.jobs != 1) o.command_line += fmt::format(" --jobs {}", o.jobs);
    if (o.reading != "thesis") o.command_line += " --reading " + o.reading;
    for (const auto& s : o.sets) o.command_line += " --set " + s;
    if (!o.studies.empty()) {
      o.command_line += " --studies ";
      for (std::size_t k = 0; k < o.studies.size(); ++k) o.command_line += (k ? "," : "") + o.studies[k];
    }
    if (!o.from.empty()) o.command_line += " --from " + o.from;
    if (o.update) o.command_line += " --update";
    const audit::AuditResult r = audit::run_audit(o);
    fmt::print("{}", audit::format_table(r.rows, false));
    for (const auto& s : r.scopes) {
      const std::string notes = audit::setting_notes(s);
      if (!notes.empty()) fmt::print("note: {}", notes);
      if (!s.error.empty()) fmt::print("{}: STOPPED: {}\n", s.scope, s.error);
      if (!s.has_baseline && !o.update)
        fmt::print("{}: no baseline; `dem2d audit --update --studies {} --why TEXT` records one\n", s.scope,
                   s.study ? s.scope : "none");
      if (s.has_baseline && s.baseline_arch != audit::build_arch())
        fmt::print("{}: baseline made by another build ({}; this one: {}): bits may differ, the bands still apply\n",
                   s.scope, s.baseline_arch, audit::build_arch());
    }
    fmt::print("audit: {} quantities: {} same bits, {} within band, {} MOVED, {} FAIL, {} GONE, {} new{}\n", r.rows.size(),
               r.count(audit::Verdict::same), r.count(audit::Verdict::within), r.count(audit::Verdict::moved),
               r.count(audit::Verdict::fail), r.count(audit::Verdict::gone), r.count(audit::Verdict::added),
               o.report.empty() ? "" : "; report in " + shown_path(o.report) + "/report.md");
    if (o.update) {
      fmt::print("audit: baselines written to {}\n", o.against);
      return;
    }
    if (r.failed()) std::exit(1);
  });
}

}  // namespace dem2d::cli
