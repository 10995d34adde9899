// The contact parameter table (contact/contact_param_table.hpp) is the one home of each
// parameter: one row per field of ContactParams; the mixing rule of two materials is the
// arithmetic mean of every field (docs/scenes.md, [[interactions]]) for the scene reader, the
// world builder and a stage change alike; a checkpoint is read by column name and refused
// when its names are not this build's; every row goes through the checkpoint and the recipe.
#include "test_support.hpp"
#include "contact/contact_param_table.hpp"
#include "io/h5_file.hpp"
#include "run/checkpoint_checksum.hpp"
#include "run/checkpoint_columns.hpp"
#include "run/simulation.hpp"
#include "sample/sample_file.hpp"
#include "scene/scene_toml.hpp"
#include "world/build_world.hpp"

#include <boost/test/unit_test.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace dem2d;
namespace fs = std::filesystem;

namespace {

using dem2d::test::contains;
using dem2d::test::error_of;
struct TmpDir : dem2d::test::TmpDir {
  TmpDir() : dem2d::test::TmpDir("dem2d_params_") {}
};


// Every field named by its member, independently of the table.
std::vector<double> fields(const ContactParams& p) {
  return {p.normal.kn,     p.normal.nu_n,      p.tangential.ks,  p.tangential.nu_s,    p.tangential.mu_s,
          p.tangential.mu_k, p.rolling.damping, p.rolling.psi, p.rolling.stiffness};
}
bool same_bits(const ContactParams& a, const ContactParams& b) {
  const auto x = fields(a), y = fields(b);
  return std::memcmp(x.data(), y.data(), x.size() * sizeof(double)) == 0;
}

// Two materials that differ in every parameter (valid values: mu_k <= mu_s, kn > 0).
ContactParams material_a() {
  ContactParams p;
  p.normal = {1.2e7, 41.38};
  p.tangential = {9.6e6, 33.10, 0.5, 0.4};
  p.rolling = {2e-6, 0.3, 1.5};
  return p;
}
ContactParams material_b() {
  ContactParams p;
  p.normal = {3.0e6, 7.0};
  p.tangential = {2.5e6, 11.0, 0.25, 0.125};
  p.rolling = {5e-7, 0.1, 0.75};
  return p;
}

// The rule of docs/scenes.md, written out field by field.
void check_is_mean(const ContactParams& m, const ContactParams& a, const ContactParams& b, const std::string& what) {
  BOOST_TEST(m.normal.kn == 0.5 * (a.normal.kn + b.normal.kn), what << ": kn");
  BOOST_TEST(m.normal.nu_n == 0.5 * (a.normal.nu_n + b.normal.nu_n), what << ": nu_n");
  BOOST_TEST(m.tangential.ks == 0.5 * (a.tangential.ks + b.tangential.ks), what << ": ks");
  BOOST_TEST(m.tangential.nu_s == 0.5 * (a.tangential.nu_s + b.tangential.nu_s), what << ": nu_s");
  BOOST_TEST(m.tangential.mu_s == 0.5 * (a.tangential.mu_s + b.tangential.mu_s), what << ": mu_s");
  BOOST_TEST(m.tangential.mu_k == 0.5 * (a.tangential.mu_k + b.tangential.mu_k), what << ": mu_k");
  BOOST_TEST(m.rolling.damping == 0.5 * (a.rolling.damping + b.rolling.damping), what << ": rolling_damping");
  BOOST_TEST(m.rolling.psi == 0.5 * (a.rolling.psi + b.rolling.psi), what << ": psi");
  BOOST_TEST(m.rolling.stiffness == 0.5 * (a.rolling.stiffness + b.rolling.stiffness), what << ": rolling_stiffness");
}

std::string contact_toml(const ContactParams& p) {
  return fmt::format("kn = {:.17g}\nnu_n = {:.17g}\nks = {:.17g}\nnu_s = {:.17g}\nmu_s = {:.17g}\nmu_k = {:.17g}\n"
                     "rolling_damping = {:.17g}\npsi = {:.17g}\nrolling_stiffness = {:.17g}\n",
                     p.normal.kn, p.normal.nu_n, p.tangential.ks, p.tangential.nu_s, p.tangential.mu_s,
                     p.tangential.mu_k, p.rolling.damping, p.rolling.psi, p.rolling.stiffness);
}

// A pile of grains on a bottom wall, stick-slip + shifted-normal rolling, with a second stage
// that sets every contact key of the material and of the wall to new values.
Scene checkpoint_scene(double& dt) {
  Scene s;
  s.source_file = "(test)";
  MaterialSpec m;
  m.name = "sand";
  m.contact = material_a();
  s.materials.push_back(m);
  GroupSpec g;
  g.name = "g";
  g.material = "sand";
  s.groups.push_back(g);
  s.tangential = TangentialLawKind::stick_slip;
  s.rolling = RollingLawKind::shifted_normal;
  s.gravity = Vec2(0, -9810.0);
  for (int k = 0; k < 30; ++k) {
    GrainSpec gs;
    gs.r = 0.5e-3 + 0.3e-3 * std::fmod(0.618034 * k, 1.0);
    gs.x = 2.2e-3 * (k % 6 + 0.5);
    gs.y = 2.2e-3 * (k / 6 + 0.5);
    s.grains.inline_grains.push_back(gs);
  }
  WallSpec w;
  w.name = "bottom";
  w.a = Vec2(-0.001, 0);
  w.b = Vec2(0.015, 0);
  w.contact = material_b();
  s.walls.push_back(w);
  s.time_step.eps = 0.1;
  StageSpec fall;
  fall.name = "fall";
  s.stages.push_back(fall);
  dt = build_world(s).dt;
  s.stages[0].end.duration = 200 * dt;
  StageSpec second;
  second.name = "new_params";
  second.end.duration = 200 * dt;
  // every row, a value of its own; lower than before so the time step stays stable
  for (const auto& row : contact_param_table()) {
    second.changes.push_back({std::string("materials.sand.") + row.key, {0.875 * row.get(material_a())}});
    second.changes.push_back({std::string("walls.bottom.") + row.key, {0.75 * row.get(material_b())}});
  }
  s.stages.push_back(second);
  return s;
}

ContactParams scaled(const ContactParams& p, double f) {
  ContactParams q = p;
  for (const auto& row : contact_param_table()) row.ref(q) = f * row.get(p);
  return q;
}

// Runs the scene to a checkpoint in its second stage; returns the file.
std::string run_to_checkpoint(const Scene& s, const TmpDir& tmp) {
  RunOptions o;
  o.quiet = true;
  o.out_file = tmp.file("cut.h5");
  o.stop_at_step = 300;
  Simulation sim(s, o);
  const auto sum = sim.run();
  BOOST_REQUIRE(sum.interrupted);
  return o.out_file;
}

Simulation resume(const Scene& s, const std::string& file) {
  RunOptions o;
  o.quiet = true;
  o.out_file = file;
  return Simulation::resume_with_scene(s, file, o);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(contact_parameters)

BOOST_AUTO_TEST_CASE(one_row_per_field_of_contact_params) {
  const auto& rows = contact_param_table();
  BOOST_TEST(rows.size() * sizeof(double) == sizeof(ContactParams));
  // each row reaches its own field: write k + 1 through row k, read every field by member
  ContactParams p;
  for (std::size_t k = 0; k < rows.size(); ++k) rows[k].ref(p) = double(k + 1);
  const auto v = fields(p);
  const std::set<double> distinct(v.begin(), v.end());
  BOOST_TEST(distinct.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) BOOST_TEST(rows[k].get(p) == double(k + 1), rows[k].key);
  // the keys of docs/scenes.md, in its order
  const std::vector<std::string> doc = {"kn",   "ks",   "nu_n",           "nu_s", "mu_s",
                                        "mu_k", "rolling_damping", "psi",  "rolling_stiffness"};
  BOOST_TEST(contact_param_keys() == doc, boost::test_tools::per_element());
  BOOST_TEST(p.normal.kn == find_contact_param("kn")->get(p));
  BOOST_TEST(p.rolling.stiffness == find_contact_param("rolling_stiffness")->get(p));
  BOOST_TEST(!find_contact_param("mu"));
}

BOOST_AUTO_TEST_CASE(docs_give_each_row_its_unit_and_range) {
  // docs/scenes.md, [[materials]]: | `key` | type | unit | default | meaning |
  std::ifstream in(std::string(DEM2D_SOURCE_DIR) + "/docs/scenes.md");
  BOOST_REQUIRE(in.good());
  std::map<std::string, std::vector<std::string>> doc;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    std::vector<std::string> cells;
    std::stringstream ss(line.substr(1));
    for (std::string c; std::getline(ss, c, '|');) {
      const auto b = c.find_first_not_of(' '), e = c.find_last_not_of(' ');
      cells.push_back(b == std::string::npos ? "" : c.substr(b, e - b + 1));
    }
    const std::string key = cells[0].substr(1, cells[0].size() - 2);
    if (find_contact_param(key) && !doc.count(key)) doc[key] = cells;  // the first table: [[materials]]
  }
  for (const auto& row : contact_param_table()) {
    BOOST_REQUIRE_MESSAGE(doc.count(row.key), "docs/scenes.md has no row for " << row.key);
    const auto& cells = doc[row.key];
    BOOST_TEST(cells[2] == row.unit, row.key);
    const std::string range = row.lower_open ? "number > 0" : "number >= 0";
    BOOST_TEST((row.lower == 0.0 && (cells[1] == range || (std::string(row.key) == "mu_k" && contains(cells[1], "0 <= number")))),
               row.key << ": docs say " << cells[1]);
  }
}

BOOST_AUTO_TEST_CASE(mixing_rule_is_the_arithmetic_mean_of_every_field) {
  const ContactParams a = material_a(), b = material_b();
  check_is_mean(mix_contact(a, b), a, b, "mix_contact(a, b)");
  check_is_mean(mix_contact(b, a), a, b, "mix_contact(b, a)");
}

BOOST_AUTO_TEST_CASE(interaction_default_and_pair_params_follow_the_same_rule) {
  const ContactParams a = material_a(), b = material_b();
  ContactParams c = material_b();
  c.normal.kn = 5e6;
  // a-b without an interaction (build_world mixes); a-c with an interaction that gives no
  // contact key (the scene reader mixes); b-c with an explicit kn over the mix.
  const std::string text = "duration = 0.001\n"
                           "[[materials]]\nname = \"a\"\n" + contact_toml(a) +
                           "[[materials]]\nname = \"b\"\n" + contact_toml(b) +
                           "[[materials]]\nname = \"c\"\n" + contact_toml(c) +
                           "[[interactions]]\nmaterials = [\"a\", \"c\"]\n"
                           "[[interactions]]\nmaterials = [\"b\", \"c\"]\nkn = 4e6\n"
                           "[[groups]]\nname = \"ga\"\nmaterial = \"a\"\n"
                           "[[groups]]\nname = \"gb\"\nmaterial = \"b\"\n"
                           "[grains]\nlist = [ { x = 0.0, y = 0.0, r = 0.001, group = \"ga\" },"
                           " { x = 0.01, y = 0.0, r = 0.001, group = \"gb\" } ]\n";
  const Scene s = parse_scene(text, "mix.toml");
  BOOST_REQUIRE(s.interactions.size() == 2u);
  check_is_mean(s.interactions[0].contact, a, c, "scene interaction a-c default");
  ContactParams bc = s.interactions[1].contact;
  BOOST_TEST(bc.normal.kn == 4e6);
  bc.normal.kn = 0.5 * (b.normal.kn + c.normal.kn);
  check_is_mean(bc, b, c, "scene interaction b-c, keys not given");

  World w = build_world(s);
  BOOST_REQUIRE(w.n_materials == 3);
  auto pair = [&](int i, int j) { return w.pair_params[std::size_t(i * w.n_materials + j)]; };
  check_is_mean(pair(0, 1), a, b, "build_world pair a-b");
  check_is_mean(pair(1, 0), a, b, "build_world pair b-a");
  BOOST_TEST(same_bits(pair(0, 2), s.interactions[0].contact), "a-c: the interaction as read");
  BOOST_TEST(same_bits(pair(0, 0), a));

  // a stage change of a's kn re-mixes a-b with the new value, leaves a-c (explicit) alone
  apply_change(w, s, SettingChange{"materials.a.kn", {2e7}});
  ContactParams a2 = a;
  a2.normal.kn = 2e7;
  check_is_mean(pair(0, 1), a2, b, "pair a-b after materials.a.kn = 2e7");
  BOOST_TEST(same_bits(pair(0, 2), s.interactions[0].contact), "a-c after the change");
  BOOST_TEST(contains(error_of([&] { apply_change(w, s, SettingChange{"materials.a.mu", {0.2}}); }),
                      "'mu' is not a contact parameter (kn, ks, nu_n"));
}

BOOST_AUTO_TEST_CASE(named_rows_read_by_name_and_refuse_other_names) {
  auto f = h5::File::create_in_memory("named rows");
  const std::vector<ContactParams> ps = {material_a(), material_b()};
  write_named_rows(f, "/c/pair_params", contact_param_rows(ps));
  // another writer's order: the columns kn and mu_k swapped, with their names
  NamedRows t = read_named_rows(f, "/c/pair_params", contact_param_keys());
  const std::size_t cols = t.columns.size();
  const auto kn = std::size_t(std::find(t.columns.begin(), t.columns.end(), "kn") - t.columns.begin());
  const auto mk = std::size_t(std::find(t.columns.begin(), t.columns.end(), "mu_k") - t.columns.begin());
  std::swap(t.columns[kn], t.columns[mk]);
  for (std::size_t r = 0; r < t.rows(); ++r) std::swap(t.values[r * cols + kn], t.values[r * cols + mk]);
  write_named_rows(f, "/c/swapped", t);
  const NamedRows back = read_named_rows(f, "/c/swapped", contact_param_keys());
  for (std::size_t r = 0; r < ps.size(); ++r) BOOST_TEST(same_bits(contact_params_at(back, r), ps[r]), "row " << r);

  // a name this build does not know, or one missing, is refused with both named
  f.set_attr("/c/swapped", "columns", "kn,ks,nu_n,nu_s,mu_s,mu_kin,rolling_damping,psi,rolling_stiffness");
  const std::string e = error_of([&] { read_named_rows(f, "/c/swapped", contact_param_keys()); });
  BOOST_TEST(contains(e, "dataset '/c/swapped' has the columns"), e);
  BOOST_TEST(contains(e, "missing: mu_k; not known here: mu_kin"), e);
  f.set_attr("/c/swapped", "columns", "kn,kn,nu_n,nu_s,mu_s,mu_k,rolling_damping,psi,rolling_stiffness");
  const std::string e2 = error_of([&] { read_named_rows(f, "/c/swapped", contact_param_keys()); });
  BOOST_TEST(contains(e2, "missing: ks; not known here: none; named twice: kn"), e2);
  f.write("/c/old", std::vector<double>(18, 1.0), 9);  // no names: a positional checkpoint
  const std::string e3 = error_of([&] { read_named_rows(f, "/c/old", contact_param_keys()); });
  BOOST_TEST(contains(e3, "dataset '/c/old' has no attribute 'columns'"), e3);
}

BOOST_AUTO_TEST_CASE(checkpoint_with_two_parameters_swapped_is_read_by_name_or_refused) {
  TmpDir tmp;
  double dt = 0;
  const Scene s = checkpoint_scene(dt);
  const std::string file = run_to_checkpoint(s, tmp);
  const ContactParams sand = scaled(material_a(), 0.875);
  {
    Simulation r = resume(s, file);
    BOOST_TEST(same_bits(r.world().pair_params[0], sand));
  }
  std::string names;
  {
    auto f = h5::File::open_rw(file);
    names = f.attr_string("/checkpoint/pair_params", "columns");
    BOOST_REQUIRE(contains(names, "kn,ks,"));
    // the names of kn and ks swapped over their columns: the column named kn now holds ks
    std::string swapped = names;
    swapped.replace(swapped.find("kn,ks,"), 6, "ks,kn,");
    f.set_attr("/checkpoint/pair_params", "columns", swapped);
    // the checksum covers the column names: signed again, so that the reading by name is reached
    f.set_attr("/checkpoint", "checksum", checkpoint_checksum(f, "/checkpoint"));
  }
  {
    Simulation r = resume(s, file);
    const ContactParams& p = r.world().pair_params[0];
    BOOST_TEST(p.normal.kn == sand.tangential.ks);
    BOOST_TEST(p.tangential.ks == sand.normal.kn);
    BOOST_TEST(p.tangential.mu_s == sand.tangential.mu_s);
  }
  {
    auto f = h5::File::open_rw(file);
    std::string renamed = names;
    renamed.replace(renamed.find("psi"), 3, "phi");
    f.set_attr("/checkpoint/pair_params", "columns", renamed);
    f.set_attr("/checkpoint", "checksum", checkpoint_checksum(f, "/checkpoint"));
  }
  const std::string e = error_of([&] { resume(s, file); });
  BOOST_TEST(contains(e, "/checkpoint/pair_params' has the columns"), e);
  BOOST_TEST(contains(e, "missing: psi; not known here: phi"), e);
  {
    // the data of two columns swapped under their names: the checksum refuses it
    auto f = h5::File::open_rw(file);
    auto v = f.read_doubles("/checkpoint/pair_params");
    std::swap(v[0], v[1]);
    f.write("/checkpoint/pair_params", v, 9);
    f.set_attr("/checkpoint/pair_params", "columns", names);
  }
  const std::string e2 = error_of([&] { resume(s, file); });
  BOOST_TEST(contains(e2, "does not match its checksum"), e2);
}

BOOST_AUTO_TEST_CASE(every_row_round_trips_through_the_checkpoint) {
  TmpDir tmp;
  double dt = 0;
  const Scene s = checkpoint_scene(dt);
  const std::string file = run_to_checkpoint(s, tmp);
  {
    auto f = h5::File::open_ro(file);
    const auto pcols = f.series_columns("/checkpoint/pair_params");
    BOOST_TEST(pcols == contact_param_keys(), boost::test_tools::per_element());
    const auto wcols = f.series_columns("/checkpoint/walls");
    for (const auto& k : contact_param_keys())
      BOOST_TEST((std::find(wcols.begin(), wcols.end(), k) != wcols.end()), "walls column " << k);
  }
  // the second stage's values are in the world only through the checkpoint: the resumed
  // world was built from the scene's first-stage values, and a started stage is not re-applied
  Simulation r = resume(s, file);
  const World& w = r.world();
  BOOST_TEST(same_bits(w.pair_params[0], scaled(material_a(), 0.875)));
  BOOST_REQUIRE(w.walls.size() == 1u);
  BOOST_TEST(same_bits(w.walls[0].params, scaled(material_b(), 0.75)));
  BOOST_TEST(!same_bits(build_world(s).pair_params[0], w.pair_params[0]));
}

BOOST_AUTO_TEST_CASE(every_recipe_row_round_trips_through_the_recipe_and_the_sample_file) {
  TmpDir tmp;
  // the recipe holds the rows of the laws the compression runs: normal and tangential
  std::vector<std::string> expected;
  for (const auto& row : contact_param_table())
    if (row.law != ContactLaw::rolling) expected.push_back(row.key);
  const auto& keys = sample::recipe_keys();
  for (const auto& k : contact_param_keys()) {
    const bool in = std::find(keys.begin(), keys.end(), k) != keys.end();
    const bool want = std::find(expected.begin(), expected.end(), k) != expected.end();
    BOOST_TEST(in == want, "recipe key " << k);
  }
  const ContactParams a = material_a();
  std::string text;
  for (const auto& k : expected) text += fmt::format("{} = {:.17g}\n", k, find_contact_param(k)->get(a));
  const sample::Recipe r = sample::parse_recipe_toml(text, "recipe.toml");
  BOOST_TEST(r.contact.normal.kn == a.normal.kn);
  BOOST_TEST(r.contact.normal.nu_n == a.normal.nu_n);
  BOOST_TEST(r.contact.tangential.ks == a.tangential.ks);
  BOOST_TEST(r.contact.tangential.nu_s == a.tangential.nu_s);
  BOOST_TEST(r.contact.tangential.mu_s == a.tangential.mu_s);
  BOOST_TEST(r.contact.tangential.mu_k == a.tangential.mu_k);
  const std::string e = error_of([&] { sample::parse_recipe_toml("psi = 0.3\n", "recipe.toml"); });
  BOOST_TEST(contains(e, "unknown recipe key 'psi'"), e);

  // through a sample file's /sample attributes
  sample::Prepared p;
  p.recipe = r;
  p.grains.resize(1);
  p.grains.set_disk(0, 1e-3, r.density);
  p.diameters = {2e-3};
  p.wall_stress = {0, 0, 0, 0};
  const Vec2 corner[4][2] = {{{0, 0}, {0, 1}}, {{1, 0}, {1, 1}}, {{0, 0}, {1, 0}}, {{0, 1}, {1, 1}}};
  for (int k = 0; k < 4; ++k) {
    Wall w;
    w.a = corner[k][0];
    w.b = corner[k][1];
    p.walls.push_back(w);
  }
  const std::string path = tmp.file("sample.h5");
  sample::save_sample(path, p);
  const sample::Recipe back = sample::read_recipe_attributes(path);
  BOOST_TEST(sample::same_recipe(back, r));
  BOOST_TEST(same_bits(back.contact, r.contact));
}

BOOST_AUTO_TEST_SUITE_END()
