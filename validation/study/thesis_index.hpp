// reports/README.md: one row per figure and table of the thesis (data/thesis_items.tsv, the
// list of the thesis catalogue), with our file, our key number against the thesis's, the run
// time and a status: reproduced / differs (by how much) / not yet. Rows come from each
// study's items.tsv in reports/<study>/, so the page is right after any single study's run,
// and a study not yet written shows its rows as "not yet".
#pragma once
#include <string>

namespace dem2d::study {

// reports_dir: the reports/ folder; items_file: data/thesis_items.tsv. Returns the number of
// thesis rows and writes <reports_dir>/README.md.
int write_thesis_index(const std::string& reports_dir, const std::string& items_file);

}  // namespace dem2d::study
