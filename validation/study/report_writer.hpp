// summary.json, report.md and items.tsv of a study, from its Report (study.hpp). One writer,
// so that every study's summary has the same schema:
//   {study, size, grains, wall_s, threads, commit,
//    metrics: [{name, value (in full: the same double read back), thesis, unit, note}], checks: [{name, pass, asserted, detail}],
//    items: [{id, file, metric, status, note}]}
#pragma once
#include "validation/study/study.hpp"

#include <string>
#include <vector>

namespace dem2d::study {

void write_summary(const Report& r, const std::string& path);
void write_report_md(const Report& r, const std::string& path);
// The study's rows of the thesis index, read back by thesis_index.cpp (tab-separated: id,
// file, value, thesis, unit, status, note, wall_s).
void write_items_tsv(const Report& r, const std::string& path);

// An index row keyed by a metric: reproduced when |ours - thesis| <= tolerance (relative to
// |thesis| when `relative`), else differs, with the difference in the note.
Item numeric_item(const std::vector<Metric>& metrics, const std::string& id, const std::string& file,
                  const std::string& metric, double tolerance, bool relative);
// An index row for a figure compared by its shape: reproduced when every named check passes.
Item shape_item(const std::vector<Check>& checks, const std::string& id, const std::string& file,
                const std::vector<std::string>& check_names, const std::string& note = "");

// Helpers for the studies' own Markdown.
std::string md_number(double v, int precision = 3);  // "-" for NaN
const Metric* find_metric(const std::vector<Metric>& metrics, const std::string& name);  // nullptr: absent
double metric_value(const std::vector<Metric>& metrics, const std::string& name);        // NaN: absent
double metric_thesis(const std::vector<Metric>& metrics, const std::string& name);       // NaN: absent
std::string format_duration(double seconds);  // "42 s", "3.2 min", "1.4 h"
// The report line naming the reading a study ran at and its settings ("" for the thesis reading
// with no settings); runs_reading: the name the runs themselves carry, when it differs (an
// assembly of a calibration's iterate, made with --set).
std::string reading_line(const std::string& reading, const std::vector<std::string>& settings,
                         const std::string& runs_reading = "");

}  // namespace dem2d::study
