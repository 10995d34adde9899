// dem2d audit: the comparison of a quantity with its baseline (verdicts, order, exit), the
// baseline file (every field read back as written, bits included; malformed files refused),
// the bands from a study's checks, the scene settings of --set, and the figure curves.
#include "run/simulation.hpp"
#include "scene/single_group_scene.hpp"
#include "test_support.hpp"
#include "validation/study/reading.hpp"
#include <boost/test/unit_test.hpp>

#include "scene/scene_patch.hpp"
#include "validation/audit/audit_run.hpp"
#include "validation/audit/band_rules.hpp"
#include "validation/audit/baseline_file.hpp"
#include "validation/audit/comparison.hpp"
#include "validation/audit/curve_file.hpp"
#include "validation/study/report_writer.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstring>
#include <ostream>
#include <limits>

using namespace dem2d;
using namespace dem2d::audit;
namespace fs = std::filesystem;
using dem2d::test::contains;
using dem2d::test::error_of;

namespace dem2d::audit {
// Boost.Test prints a failed comparison's operands
inline std::ostream& operator<<(std::ostream& o, Verdict v) { return o << verdict_word(v); }
}  // namespace dem2d::audit

namespace {

Quantity qty(const std::string& name, double value, double band, const std::string& kind = "default") {
  Quantity q;
  q.name = name;
  q.value = value;
  q.band = band;
  q.band_kind = kind;
  q.band_origin = "test";
  return q;
}

Baseline base_of(std::vector<Quantity> qs) {
  Baseline b;
  b.scope = "biaxial";
  b.size = "smoke";
  b.commit = "abc";
  b.date = "2026-01-01T00:00:00Z";
  b.arch = "test";
  b.why = "test";
  b.quantities = std::move(qs);
  return b;
}

const Row& row(const std::vector<Row>& rows, const std::string& name) {
  for (const auto& r : rows)
    if (r.name == name) return r;
  BOOST_FAIL("no row " + name);
  return rows.front();
}

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

}  // namespace

BOOST_AUTO_TEST_SUITE(audit_comparison)

BOOST_AUTO_TEST_CASE(verdicts_from_change_and_band) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Baseline b = base_of({qty("same", 1.5, 0.1), qty("inside", 10.0, 0.5), qty("edge", 10.0, 0.5),
                              qty("outside", 10.0, 0.5), qty("below", 10.0, 0.5), qty("both_nan", nan, 0.1),
                              qty("now_nan", 2.0, 0.1), qty("zero_band", 3.0, 0.0), qty("gone", 1.0, 1.0)});
  std::vector<Quantity> now = {qty("same", 1.5, 0.1),     qty("inside", 10.4, 0.5), qty("edge", 10.5, 0.5),
                               qty("outside", 10.6, 0.5), qty("below", 9.3, 0.5),   qty("both_nan", nan, 0.1),
                               qty("now_nan", nan, 0.1),  qty("zero_band", 3.0000001, 0.0), qty("added", 7.0, 1.0)};
  const auto rows = compare("biaxial", &b, now);
  BOOST_TEST(rows.size() == 10u);
  BOOST_TEST(row(rows, "same").verdict == Verdict::same);
  BOOST_TEST(row(rows, "same").ratio == 0.0);
  BOOST_TEST(row(rows, "inside").verdict == Verdict::within);
  BOOST_TEST(row(rows, "inside").change == 0.4, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(row(rows, "inside").ratio == 0.8, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(row(rows, "edge").verdict == Verdict::within);  // |change| <= band
  BOOST_TEST(row(rows, "outside").verdict == Verdict::moved);
  BOOST_TEST(row(rows, "outside").ratio == 1.2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(row(rows, "below").verdict == Verdict::moved);  // a fall counts as a rise does
  BOOST_TEST(row(rows, "below").change == -0.7, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(row(rows, "both_nan").verdict == Verdict::same);
  BOOST_TEST(row(rows, "now_nan").verdict == Verdict::moved);
  BOOST_TEST(row(rows, "zero_band").verdict == Verdict::moved);
  BOOST_TEST(std::isinf(row(rows, "zero_band").ratio));
  BOOST_TEST(row(rows, "added").verdict == Verdict::added);
  BOOST_TEST(row(rows, "gone").verdict == Verdict::gone);
  BOOST_TEST(!is_failure(Verdict::added));
  BOOST_TEST(is_failure(Verdict::gone));
}

BOOST_AUTO_TEST_CASE(band_is_the_baselines) {
  // the band that counts is the one stored with the baseline, not the one the new run measures
  const Baseline b = base_of({qty("x", 100.0, 1.0)});
  const auto rows = compare("s", &b, {qty("x", 102.0, 50.0)});
  BOOST_TEST(rows[0].band == 1.0);
  BOOST_TEST(rows[0].verdict == Verdict::moved);
}

BOOST_AUTO_TEST_CASE(verification_row_failing_its_tolerance_fails) {
  const Baseline b = base_of({qty("case/e", 0.5, 0.01, "tolerance")});
  Quantity q = qty("case/e", 0.5, 0.01, "tolerance");
  q.pass = false;  // unchanged, but now outside its tolerance against the reference
  const auto rows = compare("verification", &b, {q});
  BOOST_TEST(rows[0].verdict == Verdict::fail);
}

BOOST_AUTO_TEST_CASE(no_baseline_file_gives_new_rows) {
  const auto rows = compare("wall", nullptr, {qty("a", 1.0, 0.1), qty("b", 2.0, 0.1)});
  BOOST_TEST(rows.size() == 2u);
  for (const auto& r : rows) BOOST_TEST(r.verdict == Verdict::added);
}

BOOST_AUTO_TEST_CASE(sorted_failures_first_then_by_ratio) {
  const Baseline b = base_of({qty("a", 1.0, 1.0), qty("b", 1.0, 1.0), qty("c", 1.0, 1.0), qty("d", 1.0, 1.0)});
  auto rows = compare("s", &b, {qty("a", 1.5, 1), qty("b", 4.0, 1), qty("c", 1.9, 1), qty("d", 2.5, 1)});
  sort_rows(rows);
  BOOST_TEST(rows[0].name == "b");  // 3
  BOOST_TEST(rows[1].name == "d");  // 1.5
  BOOST_TEST(rows[2].name == "c");  // 0.9, within
  BOOST_TEST(rows[3].name == "a");  // 0.5
  const std::string t = format_table(rows, false);
  BOOST_TEST(contains(t, "s/b"));
  BOOST_TEST(contains(t, "MOVED"));
  BOOST_TEST(contains(format_table(rows, true), "| s/b | 1 | 4 | +3 |"));
}

BOOST_AUTO_TEST_CASE(audit_fails_on_a_moved_row_or_a_stopped_scope) {
  AuditResult r;
  r.rows = compare("s", nullptr, {qty("a", 1.0, 1.0)});
  BOOST_TEST(!r.failed());
  const Baseline b = base_of({qty("a", 1.0, 0.1)});
  r.rows = compare("s", &b, {qty("a", 1.2, 0.1)});
  BOOST_TEST(r.failed());
  r.rows = compare("s", &b, {qty("a", 1.05, 0.1)});
  BOOST_TEST(!r.failed());
  r.scopes.push_back({});
  r.scopes.back().error = "unstable at step 12";
  BOOST_TEST(r.failed());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(audit_baseline_file)

BOOST_AUTO_TEST_CASE(written_then_read_gives_the_same_bits) {
  Baseline b = base_of({});
  b.why = "a \"quoted\" reason\nover two lines, with a back\\slash";
  b.history = {{"2025-12-01T00:00:00Z", "0123456789ab", "first"}};
  b.quantities.push_back(qty("q_peak_s3_100kPa", 0.1 + 0.2, 1.25, "checks"));
  b.quantities.back().unit = "kPa";
  b.quantities.push_back(qty("tiny", -3.1918940113744e-14, 1e-9));
  b.quantities.push_back(qty("huge", 1.7976931348623157e308, 1e300));
  b.quantities.push_back(qty("missing", std::numeric_limits<double>::quiet_NaN(), 0.0));
  Quantity v = qty("normal_collision_restitution/e", 0.72, 7.2e-4, "tolerance");
  v.reference = 0.7200001;
  v.tolerance = 1e-3;
  b.quantities.push_back(v);
  Quantity e = qty("k0_plateau", 0.41, 0.03, "ensemble_sd");
  e.sd = 0.01;
  e.samples = 8;
  b.quantities.push_back(e);
  const Baseline r = parse_baseline(write_baseline_text(b), "(test)");
  BOOST_TEST(r.scope == b.scope);
  BOOST_TEST(r.size == b.size);
  BOOST_TEST(r.why == b.why);
  BOOST_TEST(r.arch == b.arch);
  BOOST_TEST(r.history.size() == 1u);
  BOOST_TEST(r.history[0].why == "first");
  BOOST_TEST(r.quantities.size() == b.quantities.size());
  for (std::size_t k = 0; k < b.quantities.size(); ++k) {
    BOOST_TEST(r.quantities[k].name == b.quantities[k].name);
    if (std::isnan(b.quantities[k].value)) BOOST_TEST(std::isnan(r.quantities[k].value));
    else BOOST_TEST(same_bits(r.quantities[k].value, b.quantities[k].value));
    BOOST_TEST(same_bits(r.quantities[k].band, b.quantities[k].band));
    BOOST_TEST(r.quantities[k].band_kind == b.quantities[k].band_kind);
  }
  BOOST_TEST(r.quantities[0].unit == "kPa");
  BOOST_TEST(same_bits(r.quantities[4].reference, 0.7200001));
  BOOST_TEST(r.quantities[4].tolerance == 1e-3);
  BOOST_TEST(r.quantities[5].samples == 8);
  BOOST_TEST(r.quantities[5].sd == 0.01);
}

BOOST_AUTO_TEST_CASE(file_round_trip) {
  test::TmpDir tmp("dem2d_audit_");
  const Baseline b = base_of({qty("x", 2.5, 0.05)});
  const std::string p = baseline_path(tmp.dir.string(), "biaxial", "smoke");
  BOOST_TEST(contains(p, "biaxial.smoke.json"));
  BOOST_TEST(contains(baseline_path("d", "verification", "smoke"), "d/verification.json"));
  write_baseline(b, p);
  const Baseline r = read_baseline(p);
  BOOST_TEST(r.find("x")->value == 2.5);
  BOOST_TEST(r.find("y") == nullptr);
  BOOST_TEST(contains(error_of([&] { read_baseline(tmp.file("none.json")); }), "no such file"));
}

BOOST_AUTO_TEST_CASE(malformed_files_are_refused_with_the_reason) {
  const std::string good = write_baseline_text(base_of({qty("x", 1.0, 0.1)}));
  auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    BOOST_REQUIRE(at != std::string::npos);
    t.replace(at, from.size(), to);
    return error_of([&] { parse_baseline(t, "b.json"); });
  };
  BOOST_TEST(contains(with("\"why\": \"test\"", "\"why\": \"\""), "every baseline records its reason"));
  BOOST_TEST(contains(with("\"format\": 1", "\"format\": 2"), "format 1"));
  BOOST_TEST(contains(with("\"band_kind\": \"default\"", "\"band_kind\": \"guess\""), "band_kind 'guess'"));
  BOOST_TEST(contains(with("\"band\": 0.1", "\"band\": -0.1"), "expected a number >= 0"));
  BOOST_TEST(contains(with("\"value\": 1.0,", "\"value\": \"1\","), "\"value\" is a string; expected a number"));
  BOOST_TEST(contains(with("\"band_kind\": \"default\"", "\"band_kind\": \"ensemble_sd\""), "needs \"sd\""));
  BOOST_TEST(contains(with("\"quantities\": [", "\"quantities\": [{\"name\": \"x\", \"value\": 1, \"band\": 1, \"band_kind\": "
                                                "\"default\", \"band_origin\": \"\"},"),
                      "appears twice"));
  BOOST_TEST(contains(with("}\n", "},\n"), "b.json: line"));
  BOOST_TEST(contains(with("\"format\": 1,", "\"format\": 1"), "b.json: line 3"));  // the line of the syntax error
  BOOST_TEST(error_of([&] { parse_baseline(good, "b.json"); }).empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(audit_bands)

BOOST_AUTO_TEST_CASE(bands_from_the_studys_rate_and_time_step_checks) {
  using study::Metric;
  const std::vector<Metric> ms = {
      {"q_peak_s3_100kPa", 200.0, study::no_value, "kPa", ""},
      {"phi_mob_peak_s3_100kPa", 35.0, study::no_value, "deg", ""},
      {"phi_mob_peak_initial_s3_100kPa", 40.0, study::no_value, "deg", ""},
      {"eps_v_end_s3_100kPa", 2.0, study::no_value, "%", ""},
      {"k0_plateau", 0.4, study::no_value, "-", ""},
      {"c_peak", -3.0, study::no_value, "kPa", ""},
      {"rate_check_q_peak_rel_diff", -0.9, study::no_value, "%", "s3_100kPa"},
      {"eps_check_q_peak_rel_diff", 1.5, study::no_value, "%", "s3_100kPa"},
      {"rate_check_phi_mob_peak_diff", -0.1, study::no_value, "deg", ""},
      {"eps_check_phi_mob_peak_diff", 0.2, study::no_value, "deg", ""},
      {"rate_check_eps_v_end_diff", 0.3, study::no_value, "% (strain)", ""},
      {"rate_check_phi_mob_diff", 5.0, study::no_value, "deg", ""},        // shorter stem: loses to phi_mob_peak
      {"rate_check_k0_plateau_diff", 0.01, study::no_value, "kPa", ""},    // another unit: covers nothing
  };
  const auto qs = study_quantities(ms);
  BOOST_TEST(qs.size() == ms.size());
  auto q = [&](const std::string& n) -> const Quantity& {
    for (const auto& x : qs)
      if (x.name == n) return x;
    BOOST_FAIL("no quantity " + n);
    return qs.front();
  };
  BOOST_TEST(q("q_peak_s3_100kPa").band == 3.0, boost::test_tools::tolerance(1e-12));  // 1.5 % of 200
  BOOST_TEST(q("q_peak_s3_100kPa").band_kind == "checks");
  BOOST_TEST(contains(q("q_peak_s3_100kPa").band_origin, "half the strain rate"));
  BOOST_TEST(contains(q("q_peak_s3_100kPa").band_origin, "half the time step"));
  BOOST_TEST(q("phi_mob_peak_s3_100kPa").band == 0.2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(q("phi_mob_peak_initial_s3_100kPa").band == 0.2, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(q("eps_v_end_s3_100kPa").band == 0.3, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(q("k0_plateau").band_kind == "default");
  BOOST_TEST(q("k0_plateau").band == 0.008, boost::test_tools::tolerance(1e-12));  // 2 % of 0.4
  BOOST_TEST(q("c_peak").band == 0.06, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(contains(q("c_peak").band_origin, "default"));
  BOOST_TEST(q("rate_check_q_peak_rel_diff").band_kind == "check_size");
  BOOST_TEST(q("rate_check_q_peak_rel_diff").band == 0.9, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(ensemble_band_is_half_an_sd_or_the_paired_band) {
  Quantity q;
  q.name = "q_res";
  q.value = 60;
  q.unit = "kPa";
  q.band = 3;
  q.band_kind = "checks";
  q.band_origin = "half the strain rate changes q_res by +5 %";
  const Quantity wide = ensemble_quantity(q, 10, 5, "an ensemble");  // 0.5 x 10 > 3
  BOOST_CHECK_EQUAL(wide.band, 5.0);
  BOOST_CHECK_EQUAL(wide.band_kind, "ensemble_sd");
  BOOST_CHECK_EQUAL(wide.samples, 5);
  BOOST_CHECK(!contains(wide.band_origin, "paired band is larger"));
  const Quantity kept = ensemble_quantity(q, 4, 5, "an ensemble");  // 0.5 x 4 < 3: the check's
  BOOST_CHECK_EQUAL(kept.band, 3.0);
  BOOST_CHECK_EQUAL(kept.sd, 4.0);
  BOOST_CHECK(contains(kept.band_origin, "paired band is larger and is kept: half the strain rate"));
  // no spread, or one sample: the paired band unchanged
  BOOST_CHECK_EQUAL(ensemble_quantity(q, 0, 5, "x").band_kind, "checks");
  BOOST_CHECK_EQUAL(ensemble_quantity(q, 4, 1, "x").band_kind, "checks");
}

BOOST_AUTO_TEST_CASE(update_from_one_run_keeps_the_ensembles_sd) {
  // a baseline with an ensemble band, then --update --from the outputs of one run: the new
  // value, the band max(0.5 sd, the paired band) with the old sd
  test::TmpDir tmp("dem2d_audit_");
  study::Report r;
  r.study = "three_grains";
  r.size = "smoke";
  r.commit = "abc";
  r.metrics = {{"k0_plateau", 0.43, study::no_value, "-", ""}, {"fresh", 2.0, study::no_value, "-", ""}};
  fs::create_directories(tmp.file("from/three_grains"));
  study::write_summary(r, tmp.file("from/three_grains/summary.json"));
  Baseline b = base_of({qty("k0_plateau", 0.41, 0.05, "ensemble_sd")});
  b.scope = "three_grains";
  b.quantities[0].sd = 0.1;
  b.quantities[0].samples = 5;
  fs::create_directories(tmp.file("b"));
  write_baseline(b, baseline_path(tmp.file("b"), "three_grains", "smoke"));
  AuditOptions o;
  o.from = tmp.file("from");
  o.against = tmp.file("b");
  o.studies = {"three_grains"};
  o.verification = false;
  o.update = true;
  o.why = "test";
  o.progress = false;
  run_audit(o);
  const Baseline n = read_baseline(baseline_path(tmp.file("b"), "three_grains", "smoke"));
  const Quantity* k = n.find("k0_plateau");
  BOOST_REQUIRE(k);
  BOOST_TEST(k->value == 0.43);
  BOOST_TEST(k->band_kind == "ensemble_sd");
  BOOST_TEST(k->band == 0.05);  // 0.5 x 0.1 > 2 % of 0.43
  BOOST_TEST(k->sd == 0.1);
  BOOST_TEST(k->samples == 5);
  BOOST_TEST(contains(k->band_origin, "carried from the baseline of abc"));
  const Quantity* f = n.find("fresh");  // not in the old baseline: its paired band
  BOOST_REQUIRE(f);
  BOOST_TEST(f->band_kind == "default");
  BOOST_TEST(n.history.size() == 1u);
}

BOOST_AUTO_TEST_CASE(default_band_has_a_floor) {
  const auto qs = study_quantities({{"loop_area", -3e-14, study::no_value, "kPa", ""}});
  BOOST_TEST(qs[0].band == default_floor);
}

BOOST_AUTO_TEST_CASE(verification_band_is_the_stated_tolerance) {
  const auto rel = verification_quantity("case", verify::Result::compare("e", 1e-6, 0.7205, 0.72, 1e-3, 0.1));
  BOOST_TEST(rel.name == "case/e");
  BOOST_TEST(rel.band == 0.72e-3, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(rel.band_kind == "tolerance");
  BOOST_TEST(rel.pass);
  const auto abs = verification_quantity("case", verify::Result::compare("gap", 1e-6, 2e-11, 0.0, 1e-10, 0.1));
  BOOST_TEST(abs.band == 1e-10);
  BOOST_TEST(abs.absolute);
  const auto bad = verification_quantity("case", verify::Result::compare("e", 1e-6, 0.8, 0.72, 1e-3, 0.1));
  BOOST_TEST(!bad.pass);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(audit_scene_settings)

Scene two_material_scene() {
  Scene s;
  MaterialSpec a, b;
  a.name = "sand";
  a.contact.tangential.mu_k = 0.4;
  b.name = "grain";
  b.contact.tangential.mu_k = 0.4;
  s.materials = {a, b};
  WallSpec w;
  w.name = "top";
  s.walls = {w};
  s.rolling = RollingLawKind::shifted_normal;
  return s;
}

BOOST_AUTO_TEST_CASE(settings_change_the_scene_and_count_what_they_touched) {
  Scene s = two_material_scene();
  const auto use = apply_scene_settings(s, {parse_scene_setting("model.rolling=none"),
                                            parse_scene_setting("materials.sand.mu_k=0.45"),
                                            parse_scene_setting("materials.clay.mu_k=0.3"),
                                            parse_scene_setting("materials.grain.mu_k=0.4"),
                                            parse_scene_setting("walls.*.mu_s=0.2"), parse_scene_setting("time_step.eps=0.05")});
  BOOST_TEST((s.rolling == RollingLawKind::none));
  BOOST_TEST(s.materials[0].contact.tangential.mu_k == 0.45);
  BOOST_TEST(s.materials[1].contact.tangential.mu_k == 0.4);
  BOOST_TEST(s.walls[0].contact.tangential.mu_s == 0.2);
  BOOST_TEST(s.time_step.eps == 0.05);
  BOOST_TEST(use[0].changed == 1);
  BOOST_TEST(use[1].matched == 1);
  BOOST_TEST(use[2].matched == 0);  // no material 'clay'
  BOOST_TEST(use[3].matched == 1);
  BOOST_TEST(use[3].changed == 0);  // already 0.4
  BOOST_TEST(use[4].changed == 1);
}

// A patch travels with the options of what runs: the scene given it changes, a scene built
// beside it without it does not (there is no process-wide patch), and a Simulation applies
// RunOptions::patch before it builds the world, so the world's pair parameters are the
// patched ones.
BOOST_AUTO_TEST_CASE(a_patch_reaches_only_the_scenes_it_is_given_to) {
  const ScenePatchPtr patch = ScenePatch::from_texts({"model.rolling=none", "materials.clay.psi=0"});
  Scene s = two_material_scene();
  patch->apply(s);
  BOOST_TEST((s.rolling == RollingLawKind::none));
  const auto use = patch->usage();
  BOOST_TEST(use[0].matched == 1);
  BOOST_TEST(use[0].changed == 1);
  BOOST_TEST(use[1].matched == 0);
  ScopeRun run;
  run.scope = "biaxial";
  run.use = use;
  BOOST_TEST(contains(setting_notes(run), "--set materials.clay.psi=0: no scene of biaxial has what it names"));
  patch->reset_usage();
  BOOST_TEST(patch->usage()[0].matched == 0);
  Scene t = two_material_scene();  // built while the patch exists, not given it
  BOOST_TEST((t.rolling == RollingLawKind::shifted_normal));

  Grains g;
  g.resize(2);
  g.x = {0.0, 2.0e-3};
  g.y = {0.0, 0.0};
  g.r = {1.0e-3, 1.0e-3};
  SingleGroupSpec spec{"(test)", "two grains", "sand", 2600.0, ContactParams{}, TangentialLawKind::stick_slip,
                       RollingLawKind::shifted_normal};
  spec.contact.normal.kn = 1e7;
  spec.contact.tangential.ks = 1e6;
  spec.contact.rolling.psi = 0.5;
  Scene two = single_group_scene(spec, g);
  two.stages = {StageSpec{"hold", {}, {}}};
  two.stages[0].end.duration = 1e-6;
  RunOptions ro;
  ro.quiet = true;
  ro.write_file = false;
  ro.patch = ScenePatch::from_texts({"materials.*.psi=0.25"});
  Simulation patched(two, ro);
  BOOST_TEST(patched.world().pair_params[0].rolling.psi == 0.25);
  BOOST_TEST(ro.patch->usage()[0].changed == 1);
  ro.patch = nullptr;
  Simulation plain(two, ro);
  BOOST_TEST(plain.world().pair_params[0].rolling.psi == 0.5);
}

// A scene's own deliberate variations (Scene::own_keys) keep their values under a patch for
// every scene: a psi = 0 reading stays psi = 0 when a reading sets psi = 0.17 everywhere, and
// the other keys of the same scene still take the patch.
BOOST_AUTO_TEST_CASE(a_scene_keeps_its_own_keys_under_a_patch) {
  Scene s = two_material_scene();
  s.materials[0].contact.rolling.psi = 0.0;  // the study's psi = 0 reading
  s.time_step.eps = 0.05;                    // and its halved time step
  s.own_keys = {"materials.sand.psi", "time_step.eps", "model.rolling"};
  const auto use = apply_scene_settings(s, {parse_scene_setting("materials.*.psi=0.17"),
                                            parse_scene_setting("materials.*.mu_k=0.45"),
                                            parse_scene_setting("time_step.eps=0.2"),
                                            parse_scene_setting("model.rolling=shifted_normal_literal")});
  BOOST_TEST(s.materials[0].contact.rolling.psi == 0.0);   // kept
  BOOST_TEST(s.materials[1].contact.rolling.psi == 0.17);  // 'grain' is not the scene's own
  BOOST_TEST(s.materials[0].contact.tangential.mu_k == 0.45);
  BOOST_TEST(s.time_step.eps == 0.05);
  BOOST_TEST((s.rolling == RollingLawKind::shifted_normal));
  BOOST_TEST(use[0].kept == 1);
  BOOST_TEST(use[0].changed == 1);  // the other material changed
  BOOST_TEST(use[1].kept == 0);
  BOOST_TEST(use[2].kept == 1);
  BOOST_TEST(use[2].changed == 0);
  BOOST_TEST(use[3].kept == 1);
  // without own keys the same patch changes them all
  Scene t = two_material_scene();
  apply_scene_settings(t, {parse_scene_setting("materials.*.psi=0.17"), parse_scene_setting("model.rolling=shifted_normal_literal")});
  BOOST_TEST(t.materials[0].contact.rolling.psi == 0.17);
  BOOST_TEST((t.rolling == RollingLawKind::shifted_normal_literal));
}

// A reading file: its settings checked when read, its name the file's, a bad file named with
// the key; data/readings holds the thesis, literal and (once calibrated) calibrated readings.
BOOST_AUTO_TEST_CASE(readings_are_read_checked_and_written_back) {
  namespace fs = std::filesystem;
  const study::Reading th = study::load_reading("thesis");
  BOOST_TEST(th.name == "thesis");
  BOOST_TEST(th.settings.empty());
  const study::Reading li = study::load_reading("literal");
  BOOST_TEST(li.settings.size() == 1u);
  BOOST_TEST(li.settings[0] == "model.rolling=shifted_normal_literal");
  BOOST_TEST(contains(error_of([] { study::load_reading("no_such_reading"); }), "the readings are:"));
  const fs::path dir = fs::temp_directory_path() / fs::path("dem2d_reading_test");
  fs::create_directories(dir);
  study::Reading r;
  r.name = "trial";
  r.description = "a test";
  r.settings = {"materials.sand.psi=0.175"};
  r.provenance = {{"value", "0.175"}, {"seeds", "3"}, {"study", "biaxial"}};
  const std::string path = (dir / "trial.toml").string();
  study::write_reading(r, path);
  const study::Reading back = study::load_reading(path);
  BOOST_TEST(back.name == "trial");
  BOOST_TEST(back.settings == r.settings);
  BOOST_TEST(back.provenance.at("value") == "0.175");
  BOOST_TEST(back.provenance.at("seeds") == "3");
  {
    std::ofstream f((dir / "bad.toml").string());
    f << "name = \"bad\"\nsettings = [\"materials.sand.psi=-2\"]\n";
  }
  BOOST_TEST(contains(error_of([&] { study::load_reading((dir / "bad.toml").string()); }), "key 'settings'"));
  BOOST_TEST(study::reading_report_folder("R", "thesis", "wall") == "R/wall");
  BOOST_TEST(study::reading_report_folder("R", "calibrated", "wall") == "R/calibrated/wall");
  fs::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(bad_settings_name_the_key_the_value_and_what_was_expected) {
  auto err = [](const std::string& t) { return error_of([&] { parse_scene_setting(t); }); };
  BOOST_TEST(contains(err("model.rolling=nne"), "key 'model.rolling' = 'nne': expected one of none, viscous, shifted_normal"));
  BOOST_TEST(contains(err("model.rolling=nne"), "did you mean 'none'"));
  BOOST_TEST(contains(err("materials.sand.mu_k=abc"), "key 'materials.sand.mu_k' = 'abc': expected"));
  BOOST_TEST(contains(err("materials.sand.mu_k=-1"), "= -1: expected"));
  BOOST_TEST(contains(err("materials.sand.muk=1"), "did you mean 'mu_k'"));
  BOOST_TEST(contains(err("materials.sand=1"), "expected materials.NAME.KEY"));
  BOOST_TEST(contains(err("walls.top.density=1"), "a wall has no density"));
  BOOST_TEST(contains(err("gravity=1"), "not a key a scene built in code can take"));
  BOOST_TEST(contains(err("model.rolling"), "expected key=value"));
  BOOST_TEST(contains(err("time_step.eps=0"), "expected a number > 0"));
  BOOST_TEST(contains(err("model.clip_normal=yes"), "expected true or false"));
  BOOST_TEST(err("materials.*.psi=0").empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(audit_curves)

BOOST_AUTO_TEST_CASE(thinning_keeps_the_ends_and_the_limit) {
  Curve c;
  for (int k = 0; k < 1001; ++k) {
    c.x.push_back(k);
    c.y.push_back(k * k);
  }
  const Curve t = thin(c, 400);
  BOOST_TEST(t.x.size() <= 400u);
  BOOST_TEST(t.x.size() >= 200u);
  BOOST_TEST(t.x.front() == 0.0);
  BOOST_TEST(t.x.back() == 1000.0);
  BOOST_TEST(t.y.back() == 1e6);
  Curve small;
  small.x = {1, 2};
  small.y = {3, 4};
  BOOST_TEST(thin(small, 400).x.size() == 2u);
}

BOOST_AUTO_TEST_CASE(figure_written_and_read_back) {
  test::TmpDir tmp("dem2d_audit_");
  Figure f;
  f.name = "fig_q";
  f.xlabel = "axial strain [%]";
  f.ylabel = "q [kPa]";
  f.curves = {{"sigma_3 = 50 kPa", {0, 1, 2}, {0, 10, 12.5}}, {"sigma_3 = 100 kPa", {0, 1}, {0, 20}}};
  write_figure(f, tmp.dir.string());
  const Figure all = read_figure(tmp.dir.string(), "fig_q");
  BOOST_TEST(all.xlabel == f.xlabel);
  BOOST_TEST(all.ylabel == f.ylabel);
  BOOST_TEST(all.curves.size() == 2u);
  BOOST_TEST(all.curves[0].y[2] == 12.5);
  BOOST_TEST(all.curves[1].title == "sigma_3 = 100 kPa");
  const Figure one = read_figure(tmp.dir.string(), "fig_q", {"sigma_3 = 100 kPa"});
  BOOST_TEST(one.curves.size() == 1u);
  BOOST_TEST(one.curves[0].y[1] == 20.0);
  BOOST_TEST(contains(error_of([&] { read_figure(tmp.dir.string(), "fig_q", {"sigma_3 = 75 kPa"}); }),
                      "no series 'sigma_3 = 75 kPa'"));
  BOOST_TEST(contains(error_of([&] { read_figure(tmp.dir.string(), "fig_none"); }), "no such file"));
}

BOOST_AUTO_TEST_SUITE_END()
