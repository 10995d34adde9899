#include "validation/study/report_writer.hpp"

#include "core/types.hpp"
#include "validation/study/json_file.hpp"

#include <fmt/format.h>

#include <cmath>
#include <ctime>
#include <fstream>

namespace dem2d::study {

namespace {

// A number of items.tsv: six significant digits, null for NaN (thesis_index.cpp reads it back).
std::string tsv_number(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "null"; }
// Tabs and newlines would break a row of items.tsv.
std::string tsv_field(const std::string& s) {
  std::string o;
  for (char c : s) o += (c == '\t' || c == '\n') ? ' ' : c;
  return o;
}

std::ofstream open_for_writing(const std::string& path) {
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("cannot write '{}'", path));
  return f;
}

}  // namespace

bool Report::passed() const {
  for (const auto& c : checks)
    if (c.asserted && !c.pass) return false;
  return true;
}

std::string md_number(double v, int precision) {
  if (!std::isfinite(v)) return "-";
  return fmt::format("{:.{}g}", v, precision);
}

const Metric* find_metric(const std::vector<Metric>& metrics, const std::string& name) {
  for (const auto& m : metrics)
    if (m.name == name) return &m;
  return nullptr;
}

double metric_value(const std::vector<Metric>& metrics, const std::string& name) {
  const Metric* m = find_metric(metrics, name);
  return m ? m->value : no_value;
}

double metric_thesis(const std::vector<Metric>& metrics, const std::string& name) {
  const Metric* m = find_metric(metrics, name);
  return m ? m->thesis : no_value;
}

std::string format_duration(double s) {
  if (s < 120) return fmt::format("{:.1f} s", s);
  if (s < 7200) return fmt::format("{:.1f} min", s / 60);
  return fmt::format("{:.2f} h", s / 3600);
}

Item numeric_item(const std::vector<Metric>& metrics, const std::string& id, const std::string& file,
                  const std::string& metric, double tolerance, bool relative) {
  Item it{id, file, metric, "differs", ""};
  const Metric* m = find_metric(metrics, metric);
  if (!m || !std::isfinite(m->value) || !std::isfinite(m->thesis)) {
    it.note = fmt::format("no number for {}", metric);
    return it;
  }
  const double d = m->value - m->thesis;
  const double err = relative ? std::abs(d) / std::abs(m->thesis) : std::abs(d);
  it.status = err <= tolerance ? "reproduced" : "differs";
  it.note = relative ? fmt::format("{:+.1f} % (tolerance {:.0f} %)", 100 * d / std::abs(m->thesis), 100 * tolerance)
                     : fmt::format("{:+.3g} {} (tolerance {:.3g})", d, m->unit, tolerance);
  return it;
}

Item shape_item(const std::vector<Check>& checks, const std::string& id, const std::string& file,
                const std::vector<std::string>& check_names, const std::string& note) {
  Item it{id, file, "", "reproduced", note};
  std::string failed;
  for (const auto& n : check_names) {
    bool found = false;
    for (const auto& c : checks)
      if (c.name == n) {
        found = true;
        if (!c.pass) failed += (failed.empty() ? "" : ", ") + n;
      }
    if (!found) failed += (failed.empty() ? "" : ", ") + n + " (not run)";
  }
  if (check_names.empty()) it.status = "drawn";  // no check: to compare by eye
  if (!failed.empty()) {
    it.status = "differs";
    it.note = "fails " + failed + (note.empty() ? "" : "; " + note);
  }
  return it;
}

std::string reading_line(const std::string& reading, const std::vector<std::string>& settings,
                         const std::string& runs_reading) {
  if (settings.empty() && reading == "thesis") return "";
  std::string s;
  for (const auto& x : settings) s += (s.empty() ? "`" : ", `") + x + "`";
  return fmt::format("**Reading: {}**{}{}{}. The thesis's parameters as written are the reading `thesis` "
                     "(reports/README.md puts both side by side); a study's own variations (its psi = 0 and psi = 1 "
                     "readings, its halved time step) keep their values.\n\n",
                     reading, s.empty() ? "" : ": every scene with ", s,
                     !runs_reading.empty() && runs_reading != reading
                         ? fmt::format(" (the runs were made with these settings under the name `{}`: the same "
                                       "model, e.g. a calibration's iterate)",
                                       runs_reading)
                         : std::string());
}

void write_summary(const Report& R, const std::string& path) {
  Json j = Json::object();
  j["study"] = R.study;
  j["size"] = R.size;
  j["grains"] = R.grains;
  j["wall_s"] = six_digits(R.wall_s);
  j["threads"] = R.threads;
  j["commit"] = R.commit;
  j["reading"] = R.reading;
  j["settings"] = R.settings;
  j["headline_only"] = R.headline_only;
  // A metric's value in full (the shortest text that reads back as the same double), so that
  // `dem2d audit --from` compares the bits the study computed.
  Json metrics = Json::array(), checks = Json::array(), items = Json::array();
  for (const Metric& m : R.metrics)
    metrics.push_back(Json::object({{"name", m.name}, {"value", m.value}, {"thesis", six_digits(m.thesis)},
                                    {"unit", m.unit}, {"note", m.note}}));
  for (const Check& c : R.checks)
    checks.push_back(Json::object({{"name", c.name}, {"pass", c.pass}, {"asserted", c.asserted}, {"detail", c.detail}}));
  for (const Item& i : R.items)
    items.push_back(Json::object({{"id", i.id}, {"file", i.file}, {"metric", i.metric}, {"status", i.status},
                                  {"note", i.note}}));
  j["metrics"] = std::move(metrics);
  j["checks"] = std::move(checks);
  j["items"] = std::move(items);
  j["pass"] = R.passed();
  write_json_file(j, path);
}

void write_report_md(const Report& R, const std::string& path) {
  fmt::memory_buffer b;
  auto o = std::back_inserter(b);
  std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  // The title is the page's one first-level heading, whether or not the study wrote its "# ".
  const std::string title = R.text.title.empty() ? R.study : R.text.title;
  fmt::format_to(o, "{}{}\n\n", title.rfind("# ", 0) == 0 ? "" : "# ", title);
  const bool dirty = R.commit.size() > 6 && R.commit.substr(R.commit.size() - 6) == "+dirty";
  fmt::format_to(o,
                 "Generated by `dem2d reproduce {} --size {} --jobs {}{}` at commit `{}`{} on {}. Run time **{}** of "
                 "wall time with {} run(s) at once, each on one thread. Every number and figure below comes from this "
                 "run.\n\n",
                 R.study, R.size, R.threads, R.reading == "thesis" ? "" : " --reading " + R.reading, R.commit,
                 dirty ? " (the engine or study sources had changes not yet committed)" : "", date,
                 format_duration(R.wall_s), R.threads);
  fmt::format_to(o, "{}", reading_line(R.reading, R.settings));
  if (R.headline_only)
    fmt::format_to(o, "**Headline runs only** (a calibration iterate): the readings and the rate and time-step "
                      "checks were not run.\n\n");
  if (!R.text.setup.empty()) fmt::format_to(o, "## Set-up\n\n{}\n", R.text.setup);
  if (!R.text.results.empty()) fmt::format_to(o, "## Results\n\n{}\n", R.text.results);
  // Every metric the thesis gives a number for: ours, the thesis's, the difference.
  bool any = false;
  for (const auto& m : R.metrics) any = any || std::isfinite(m.thesis);
  if (any) {
    fmt::format_to(o, "## Every number against the thesis\n\n| quantity | ours | thesis | difference | unit | note |\n"
                      "|---|---|---|---|---|---|\n");
    for (const auto& m : R.metrics) {
      if (!std::isfinite(m.thesis)) continue;
      const double d = m.value - m.thesis;
      const std::string rel =
          std::abs(m.thesis) > 0 && std::isfinite(d) ? fmt::format(" ({:+.1f} %)", 100 * d / std::abs(m.thesis)) : "";
      fmt::format_to(o, "| {} | {} | {} | {}{} | {} | {} |\n", m.name, md_number(m.value, 4), md_number(m.thesis, 4),
                     md_number(d, 3), rel, m.unit, m.note);
    }
    fmt::format_to(o, "\n");
  }
  fmt::format_to(o, "## Checks\n\n`--size smoke` exits non-zero when an asserted check fails.\n\n");
  for (const auto& c : R.checks)
    fmt::format_to(o, "- {} **{}**{}: {}\n", c.pass ? "pass" : "FAIL", c.name, c.asserted ? "" : " (reported only)",
                   c.detail);
  fmt::format_to(o, "\n");
  if (!R.items.empty()) {
    fmt::format_to(o, "## The thesis's figures and tables here\n\n| thesis | ours | key number | status |\n"
                      "|---|---|---|---|\n");
    for (const auto& i : R.items) {
      const Metric* m = find_metric(R.metrics, i.metric);
      std::string key = "-";
      if (m)
        key = fmt::format("{} = {} {}{}", m->name, md_number(m->value, 4), m->unit,
                          std::isfinite(m->thesis) ? fmt::format(" (thesis {})", md_number(m->thesis, 4)) : "");
      fmt::format_to(o, "| {} | [{}]({}) | {} | {}{} |\n", i.id, i.file, i.file, key, i.status,
                     i.note.empty() ? "" : ": " + i.note);
    }
    fmt::format_to(o, "\n");
  }
  if (!R.text.discussion.empty()) fmt::format_to(o, "## Discussion\n\n{}\n", R.text.discussion);
  fmt::format_to(o, "## Other metrics\n\n| quantity | value | unit | note |\n|---|---|---|---|\n");
  for (const auto& m : R.metrics)
    if (!std::isfinite(m.thesis)) fmt::format_to(o, "| {} | {} | {} | {} |\n", m.name, md_number(m.value, 4), m.unit, m.note);
  fmt::format_to(o, "\n");
  if (!R.text.regenerate.empty()) fmt::format_to(o, "## Files not kept here\n\n{}\n", R.text.regenerate);
  std::ofstream f = open_for_writing(path);
  f << fmt::to_string(b);
}

void write_items_tsv(const Report& R, const std::string& path) {
  std::ofstream f = open_for_writing(path);
  f << "# id\tfile\tvalue\tthesis\tunit\tmetric\tstatus\tnote\twall_s\tcommit\tsize\n";
  for (const auto& i : R.items) {
    const Metric* m = find_metric(R.metrics, i.metric);
    f << tsv_field(i.id) << '\t' << tsv_field(i.file) << '\t' << (m ? tsv_number(m->value) : "null") << '\t'
      << (m ? tsv_number(m->thesis) : "null") << '\t' << (m ? tsv_field(m->unit) : "") << '\t' << tsv_field(i.metric)
      << '\t' << tsv_field(i.status) << '\t' << tsv_field(i.note) << '\t' << tsv_number(R.wall_s) << '\t'
      << tsv_field(R.commit) << '\t' << tsv_field(R.size) << '\n';
  }
}

}  // namespace dem2d::study
