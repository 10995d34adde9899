#include "validation/study/thesis_index.hpp"

#include "core/split.hpp"
#include "core/types.hpp"
#include "validation/study/report_writer.hpp"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

namespace dem2d::study {

namespace {

struct ThesisItem {
  std::string id, what, study;
};

struct OurRow {
  std::string file, value, thesis, unit, metric, status, note, wall_s, commit, size;
};

std::vector<ThesisItem> read_thesis_items(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw InputError(fmt::format("cannot read the list of the thesis's figures '{}'", path));
  std::vector<ThesisItem> out;
  std::string line;
  int n = 0;
  while (std::getline(f, line)) {
    ++n;
    if (line.empty() || line[0] == '#') continue;
    const auto c = split(line, '\t');
    if (c.size() != 3)
      throw InputError(fmt::format("{}:{}: {} tab-separated fields; expected 3 (id, what, study)", path, n, c.size()));
    out.push_back({c[0], c[1], c[2]});
  }
  return out;
}

// reports/<study>/items.tsv (report_writer.hpp): id -> our row
std::map<std::string, OurRow> read_our_rows(const std::string& path) {
  std::map<std::string, OurRow> out;
  std::ifstream f(path);
  if (!f) return out;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    const auto c = split(line, '\t');
    if (c.size() < 11) continue;
    out[c[0]] = {c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8], c[9], c[10]};
  }
  return out;
}

std::string number_cell(const std::string& json_number) {
  if (json_number == "null" || json_number.empty()) return "-";
  return md_number(std::stod(json_number), 4);
}

}  // namespace

int write_thesis_index(const std::string& reports_dir, const std::string& items_file) {
  const std::vector<ThesisItem> items = read_thesis_items(items_file);
  // the thesis reading in reports/<study>, the calibrated one (when run) in
  // reports/calibrated/<study> (reading.hpp)
  std::map<std::string, std::map<std::string, OurRow>> ours, cal;  // study -> id -> row
  for (const auto& i : items)
    if (!ours.count(i.study)) {
      ours[i.study] = read_our_rows(reports_dir + "/" + i.study + "/items.tsv");
      cal[i.study] = read_our_rows(reports_dir + "/calibrated/" + i.study + "/items.tsv");
    }
  bool any_cal = false;
  for (const auto& [s, m] : cal) any_cal = any_cal || !m.empty();
  int reproduced = 0, differs = 0, drawn = 0, not_yet = 0;
  int c_reproduced = 0, c_differs = 0, c_drawn = 0, c_not_yet = 0;
  fmt::memory_buffer b;
  auto o = std::back_inserter(b);
  std::string rows;
  auto status_cell = [](const OurRow& r) { return r.status + (r.note.empty() ? "" : ": " + r.note); };
  for (const auto& i : items) {
    const auto& st = ours[i.study];
    const auto it = st.find(i.id);
    const auto& ct = cal[i.study];
    const auto ic = ct.find(i.id);
    std::string cal_cells;
    if (any_cal) {
      if (ic == ct.end()) {
        ++c_not_yet;
        cal_cells = " - | not yet |";
      } else {
        const OurRow& c = ic->second;
        (c.status == "reproduced" ? c_reproduced : c.status == "drawn" ? c_drawn : c_differs) += 1;
        cal_cells = fmt::format(" [{}](calibrated/{}/{}) | {} |", number_cell(c.value), i.study, c.file,
                                status_cell(c));
      }
    }
    if (it == st.end()) {
      ++not_yet;
      rows += fmt::format("| {} | {} | {} | - | - | - | - | not yet |{}\n", i.id, i.what, i.study, cal_cells);
      continue;
    }
    const OurRow& r = it->second;
    (r.status == "reproduced" ? reproduced : r.status == "drawn" ? drawn : differs) += 1;
    const std::string key = r.metric.empty() ? "-" : fmt::format("{} [{}]", r.metric, r.unit);
    rows += fmt::format("| {} | {} | [{}]({}/{}) | {} | {} | {} | {} ({}) | {} |{}\n", i.id, i.what, r.file, i.study,
                        r.file, key, number_cell(r.thesis), number_cell(r.value),
                        r.wall_s == "null" ? "-" : format_duration(std::stod(r.wall_s)), r.size, status_cell(r),
                        cal_cells);
  }
  fmt::format_to(o,
                 "# The thesis, figure by figure\n\n"
                 "One row per figure and table of Khellaf (2025) that dem2d reproduces (the list is "
                 "`data/thesis_items.tsv`). Each row links our figure, gives the key number ours against the "
                 "thesis's, the run time of the study that made it (and its size: smoke is the reduced sample CI "
                 "runs, full the thesis's), and a status: **reproduced** (within the stated tolerance of the thesis's "
                 "number, or its shape checks pass), **differs** (with the difference), **drawn** (a picture with no "
                 "number to compare: set it beside the thesis's), or **not yet** (no study writes it yet). Each study's own report.md, in its folder, has the set-up, "
                 "every number, the checks and the discussion.\n\n"
                 "Two readings of the thesis's model (data/readings/): **thesis**, its parameters as written "
                 "(reports/STUDY/), and **calibrated**, the same model with the one parameter psi of eq. 4.6 set so "
                 "that the biaxial phi_peak is the thesis's (reports/calibrated/STUDY/; how: "
                 "[calibration/report.md](calibration/report.md)). The thesis's own conclusions, tested at both: "
                 "[conclusions.md](conclusions.md).\n\n"
                 "Regenerate: `dem2d reproduce all --size full --jobs 2` (every study at the thesis reading), "
                 "`dem2d reproduce all --size full --jobs 2 --reading calibrated`, or `dem2d reproduce STUDY` "
                 "for one; this page is rewritten after each.\n\n"
                 "**{} rows at the thesis reading: {} reproduced, {} differ, {} drawn, {} not yet.**{}\n\n"
                 "| thesis | what | ours | key number | thesis | ours, thesis reading | run time (size) | status |{}\n"
                 "|---|---|---|---|---|---|---|---|{}\n{}\n",
                 items.size(), reproduced, differs, drawn, not_yet,
                 any_cal ? fmt::format(" **At the calibrated reading: {} reproduced, {} differ, {} drawn, {} not yet.**",
                                       c_reproduced, c_differs, c_drawn, c_not_yet)
                         : std::string(),
                 any_cal ? " ours, calibrated | status, calibrated |" : "", any_cal ? "---|---|" : "", rows);
  std::filesystem::create_directories(reports_dir);
  const std::string path = reports_dir + "/README.md";
  std::ofstream f(path);
  if (!f) throw InputError(fmt::format("cannot write '{}'", path));
  f << fmt::to_string(b);
  return int(items.size());
}

}  // namespace dem2d::study
