// The study layer's plan, runs and ensembles: the spread of a metric (mean, sd, 95 % t
// interval against hand-computed values), summary.json read back as written, the plan's ids
// and folders, a run's completeness by its stamp, the assembly of a toy study whose metric is
// its seed (and the audit's bands read from it), and the mean-with-band curves from plot_lines
// data.
#include <boost/test/unit_test.hpp>

#include "plot/pictures.hpp"
#include "test_support.hpp"
#include "validation/audit/audit_run.hpp"
#include "validation/study/band_figure.hpp"
#include "validation/study/ensemble.hpp"
#include "validation/study/ensemble_stats.hpp"
#include "validation/study/report_writer.hpp"
#include "validation/study/json_file.hpp"
#include "validation/study/run_plan.hpp"
#include "validation/study/summary_reader.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

using namespace dem2d;
using namespace dem2d::study;
using dem2d::test::contains;
using dem2d::test::error_of;
using dem2d::test::TmpDir;
namespace fs = std::filesystem;

namespace {

// A study without physics: one metric, its sample seed (0 for a plain run: the recipe's 1),
// one check that fails for seed 3.
Study toy_study() {
  Study s;
  s.name = "toy";
  s.title = "toy";
  s.thesis = "-";
  s.run = [](const Options& o) {
    Report r;
    const double seed = o.seed == 0 ? 1.0 : double(o.seed);
    r.metrics = {{"seed", seed, 2.5, "-", ""}, {"constant", 7.0, study::no_value, "kPa", ""}};
    r.checks = {{"not_three", seed != 3, "seed", true}};
    r.items = {{"Fig 0", "none.png", "seed", "reproduced", ""}};
    return r;
  };
  return s;
}

std::string slurp(const std::string& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(ensemble)

BOOST_AUTO_TEST_CASE(spread_mean_sd_t_interval) {
  // 1..5: mean 3, sd sqrt(2.5), t(0.975, 4) = 2.776445 (tables), half width t sd / sqrt(5)
  const Spread s = spread_of({1, 2, 3, 4, 5});
  BOOST_CHECK_EQUAL(s.n, 5);
  BOOST_CHECK_CLOSE(s.mean, 3.0, 1e-12);
  BOOST_CHECK_CLOSE(s.sd, std::sqrt(2.5), 1e-12);
  const double half = 2.776445 * std::sqrt(2.5) / std::sqrt(5.0);
  BOOST_CHECK_CLOSE(s.hi - s.mean, half, 1e-4);
  BOOST_CHECK_CLOSE(s.mean - s.lo, half, 1e-4);
  // a NaN is left out and counted; two values: t(0.975, 1) = 12.7062
  const Spread t = spread_of({1, study::no_value, 3});
  BOOST_CHECK_EQUAL(t.n, 2);
  BOOST_CHECK_EQUAL(t.missing, 1);
  BOOST_CHECK_CLOSE(t.mean, 2.0, 1e-12);
  BOOST_CHECK_CLOSE(t.hi - t.mean, 12.7062 * std::sqrt(2.0) / std::sqrt(2.0), 1e-3);
  // one value: a mean, no sd
  const Spread u = spread_of({4});
  BOOST_CHECK_EQUAL(u.n, 1);
  BOOST_CHECK(std::isnan(u.sd) && std::isnan(u.lo));
}

BOOST_AUTO_TEST_CASE(summary_reads_back_what_is_written) {
  TmpDir tmp("dem2d_ens_");
  Report r;
  r.study = "x";
  r.size = "smoke";
  r.commit = "abc+dirty";
  r.grains = 431;
  r.wall_s = 12.5;
  r.threads = 2;
  r.metrics = {{"phi_peak", 35.5005, 29.86, "deg", "a \"quoted\" note\twith tab"}, {"nan_one", study::no_value, study::no_value, "-", ""},
               {"full_bits", 0.1 + 0.2, 1.0 / 3.0, "-", ""}};
  r.checks = {{"c1", true, "detail", true}, {"c2", false, "d2", false}};
  r.items = {{"Fig 3.19", "fig.png", "phi_peak", "differs", "+5.6 deg"}};
  write_summary(r, tmp.file("summary.json"));
  const Report b = read_summary(tmp.file("summary.json"));
  BOOST_CHECK_EQUAL(b.study, "x");
  BOOST_CHECK_EQUAL(b.commit, "abc+dirty");
  BOOST_CHECK_EQUAL(b.grains, 431u);
  BOOST_CHECK_EQUAL(b.threads, 2);
  BOOST_REQUIRE_EQUAL(b.metrics.size(), 3u);
  BOOST_CHECK_CLOSE(b.metrics[0].value, 35.5005, 1e-9);
  BOOST_CHECK_CLOSE(b.metrics[0].thesis, 29.86, 1e-9);
  BOOST_CHECK_EQUAL(b.metrics[0].note, "a \"quoted\" note\twith tab");
  BOOST_CHECK(std::isnan(b.metrics[1].value));
  // a metric's value in full, the thesis's with six significant digits (as summaries always had)
  BOOST_CHECK_EQUAL(b.metrics[2].value, 0.1 + 0.2);
  BOOST_CHECK_EQUAL(b.metrics[2].thesis, 0.333333);
  BOOST_REQUIRE_EQUAL(b.checks.size(), 2u);
  BOOST_CHECK(b.checks[0].pass && !b.checks[1].pass && !b.checks[1].asserted);
  BOOST_CHECK_EQUAL(b.items[0].file, "fig.png");
  BOOST_CHECK(b.passed());  // c2 fails but is not asserted
  const std::string e = error_of([] { parse_summary("{\"study\": \"x\"}", "bad.json"); });
  BOOST_CHECK(contains(e, "bad.json") && contains(e, "size"));
  BOOST_CHECK(contains(error_of([] { parse_summary("{\"study\": ", "cut.json"); }), "cut.json: line 1"));
}

BOOST_AUTO_TEST_CASE(plan_ids_folders_and_lookup) {
  const Study s = toy_study();
  const auto one = plan_runs(s, "smoke", 1, "/r/toy");
  BOOST_REQUIRE_EQUAL(one.size(), 1u);
  BOOST_CHECK_EQUAL(one[0].id, "toy");
  BOOST_CHECK_EQUAL(one[0].out, "/r/toy");
  BOOST_CHECK_EQUAL(one[0].seed, 0u);  // a plain run keeps the recipes' seeds
  const auto three = plan_runs(s, "full", 3, "/r/toy");
  BOOST_REQUIRE_EQUAL(three.size(), 3u);
  BOOST_CHECK_EQUAL(three[2].id, "toy/seed_3");
  BOOST_CHECK_EQUAL(three[2].out, "/r/toy/seed_3");
  BOOST_CHECK_EQUAL(three[2].seed, 3u);
  BOOST_CHECK_EQUAL(&find_run(three, "toy/seed_2"), &three[1]);
  const std::string e = error_of([&] { find_run(three, "toy/seed_9"); });
  BOOST_CHECK(contains(e, "toy/seed_9") && contains(e, "toy/seed_1, toy/seed_2, toy/seed_3"));
  BOOST_CHECK(contains(error_of([&] { plan_runs(s, "smoke", 0, "/r"); }), "--seeds 0"));
  BOOST_CHECK(contains(plan_line(three[0]), "\"id\": \"toy/seed_1\""));
  BOOST_CHECK(contains(assemble_line(three, "/r/toy"), "\"needs\": [\"toy/seed_1\", \"toy/seed_2\", \"toy/seed_3\"]"));
}

BOOST_AUTO_TEST_CASE(run_complete_by_its_stamp) {
  TmpDir tmp("dem2d_ens_");
  const Study s = toy_study();
  Options o;
  o.progress = false;
  const auto plan = plan_runs(s, "smoke", 2, tmp.file("toy"));
  BOOST_CHECK(!run_complete(plan[1], "k1"));
  execute_run(s, plan[1], o, "k1");
  BOOST_CHECK(run_complete(plan[1], "k1"));
  BOOST_CHECK(!run_complete(plan[1], "k2"));  // another program: run it again
  BOOST_CHECK(run_present(plan[1]));
  BOOST_CHECK(!run_complete(plan[0], "k1"));
  fs::remove(plan[1].out + "/report.md");  // an output gone: not complete
  BOOST_CHECK(!run_complete(plan[1], "k1"));
  BOOST_CHECK(!run_present(plan[1]));
}

BOOST_AUTO_TEST_CASE(assembly_of_a_toy_ensemble) {
  TmpDir tmp("dem2d_ens_");
  const Study s = toy_study();
  Options o;
  o.progress = false;
  const auto plan = plan_runs(s, "smoke", 4, tmp.file("toy"));
  BOOST_CHECK(contains(error_of([&] { assemble(s, plan, tmp.file("toy")); }), "none of the 4 run(s)"));
  for (int k : {0, 1, 3}) execute_run(s, plan[k], o, "k");
  const Assembly a = assemble(s, plan, tmp.file("toy"));
  BOOST_CHECK_EQUAL(a.present.size(), 3u);
  BOOST_REQUIRE_EQUAL(a.missing.size(), 1u);
  BOOST_CHECK_EQUAL(a.missing[0], "toy/seed_3");
  BOOST_CHECK(a.pass);  // seed 3, whose check fails, is the missing one
  const Report r = read_summary(tmp.file("toy/summary.json"));
  // summary.json keeps 6 significant digits
  BOOST_CHECK_EQUAL(metric_value(r.metrics, "seed"), 2.33333);
  const Json js = read_json_file(tmp.file("toy/summary.json"));
  BOOST_CHECK(js["missing"] == Json::array({"toy/seed_3"}));
  BOOST_CHECK(js["metrics"][0]["values"] == Json::array({1.0, 2.0, 4.0}));
  const std::string md = slurp(tmp.file("toy/report.md"));
  BOOST_CHECK(contains(md, "Missing runs") && contains(md, "`toy/seed_3`"));
  BOOST_CHECK(contains(md, "| seed | 2.333 +- 1.5 |"));  // mean 7/3, sd 1.528
  execute_run(s, plan[2], o, "k");
  const Assembly all = assemble(s, plan, tmp.file("toy"));
  BOOST_CHECK(all.missing.empty());
  BOOST_CHECK(!all.pass);  // seed 3's asserted check fails: the ensemble's fails
  BOOST_CHECK(contains(slurp(tmp.file("toy/summary.json")), "passes in 3 of 4 samples (fails in toy/seed_3)"));

  // the audit's bands from it (dem2d audit --update --from the folder): seed 1's value, and
  // max(0.5 sd, the paired band); seeds 1, 2, 3, 4: sd 1.29099, half of it 0.645 (3 digits),
  // the paired band of "seed" 2 % of 1. "constant" (sd 0) keeps its paired band.
  audit::AuditOptions ao;
  ao.size = "smoke";
  for (const std::string from : {tmp.file("toy"), tmp.dir.string()}) {
    ao.from = from;
    const audit::ScopeRun sr = audit::read_study_outputs(ao, s);
    BOOST_CHECK_EQUAL(sr.run_dir, tmp.file("toy/seed_1"));
    BOOST_REQUIRE_EQUAL(sr.now.size(), 2u);
    const audit::Quantity& q = sr.now[0];
    BOOST_CHECK_EQUAL(q.name, "seed");
    BOOST_CHECK_EQUAL(q.value, 1.0);
    BOOST_CHECK_EQUAL(q.band_kind, "ensemble_sd");
    BOOST_CHECK_CLOSE(q.sd, std::sqrt(5.0 / 3.0), 1e-3);  // 6 digits in summary.json
    BOOST_CHECK_EQUAL(q.samples, 4);
    BOOST_CHECK_CLOSE(q.band, 0.645, 1e-9);
    BOOST_CHECK(contains(q.band_origin, "0.5 x the seed-to-seed sd 1.291"));
    BOOST_CHECK_EQUAL(sr.now[1].band_kind, "default");
    BOOST_CHECK_CLOSE(sr.now[1].band, 0.14, 1e-9);
    BOOST_CHECK(sr.failed_checks.empty());  // seed 1's own checks pass
  }
  // another study reads it (summary_reader.hpp): the mean with its spread, or seed 1's own
  const auto mean = read_study_metric(tmp.file("other"), "toy", "seed");
  BOOST_REQUIRE(mean);
  BOOST_CHECK_CLOSE(mean->value, 2.5, 1e-9);
  BOOST_CHECK_EQUAL(mean->samples, 4);
  BOOST_CHECK_CLOSE(mean->sd, std::sqrt(5.0 / 3.0), 1e-3);
  BOOST_CHECK(contains(mean->source, "mean of 4 samples, beside this report"));
  const auto first = read_study_metric(tmp.file("other"), "toy", "seed", Sample::first);
  BOOST_REQUIRE(first);
  BOOST_CHECK_EQUAL(first->value, 1.0);
  BOOST_CHECK(contains(first->source, "its first sample toy/seed_1"));
  BOOST_CHECK(!read_study_metric(tmp.file("other"), "toy", "no_such_metric"));

  ao.size = "full";
  ao.from = tmp.file("toy");
  BOOST_CHECK(contains(error_of([&] { audit::read_study_outputs(ao, s); }), "is of size smoke; expected full"));
}

BOOST_AUTO_TEST_CASE(band_of_curves_on_other_grids) {
  TmpDir tmp("dem2d_ens_");
  // y = x on 0, 0.5, ..., 4 and y = x + 2 on 0.25, 1.25, 2.25, 3.25: the band runs over the
  // range both cover, [0.5, 3.0] of the first's points; mean x + 1, sd sqrt(2)
  plot::Line a{"one", {}, {}}, b{"one", {}, {}};
  for (int k = 0; k <= 8; ++k) a.x.push_back(0.5 * k), a.y.push_back(0.5 * k);
  for (int k = 0; k < 4; ++k) b.x.push_back(0.25 + k), b.y.push_back(2.25 + k);
  fs::create_directories(tmp.file("r1"));
  fs::create_directories(tmp.file("r2"));
  plot::plot_lines({a}, "x", "y", tmp.file("r1/f.png"), false, false, "t");
  plot::plot_lines({b}, "x", "y", tmp.file("r2/f.png"), false, false, "t");
  const auto c1 = read_line_series(tmp.file("r1/f.dat"));
  BOOST_REQUIRE_EQUAL(c1.size(), 1u);
  BOOST_CHECK_EQUAL(c1[0].title, "one");
  BOOST_CHECK_EQUAL(c1[0].x.size(), 9u);
  const auto band = band_of({c1, read_line_series(tmp.file("r2/f.dat"))});
  BOOST_REQUIRE_EQUAL(band.size(), 1u);
  BOOST_REQUIRE_EQUAL(band[0].x.size(), 6u);  // 0.5, 1.0, ..., 3.0
  BOOST_CHECK_CLOSE(band[0].x.front(), 0.5, 1e-9);
  BOOST_CHECK_CLOSE(band[0].x.back(), 3.0, 1e-9);
  for (std::size_t k = 0; k < band[0].x.size(); ++k) {
    BOOST_CHECK_CLOSE(band[0].mean[k], band[0].x[k] + 1, 1e-9);
    BOOST_CHECK_CLOSE(band[0].sd[k], std::sqrt(2.0), 1e-9);
  }
  BOOST_CHECK(draw_band_figure({tmp.file("r1"), tmp.file("r2")}, "f", tmp.dir.string()));
  BOOST_CHECK(fs::file_size(tmp.file("f.png")) > 0);
  BOOST_CHECK(contains(slurp(tmp.file("f.gp")), "filledcurves"));
  // another count of series, or a curve going back in x: no band
  BOOST_CHECK(band_of({c1, {}}).empty());
  plot::Line back{"back", {0, 1, 0.5}, {0, 1, 2}};
  plot::plot_lines({back}, "x", "y", tmp.file("r2/g.png"), false, false, "t");
  BOOST_CHECK(read_line_series(tmp.file("r2/g.dat")).empty());
}

BOOST_AUTO_TEST_SUITE_END()
