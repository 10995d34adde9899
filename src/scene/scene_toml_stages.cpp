// Scene file: the [[stages]] (their end conditions, the keys their set tables change, ramps)
// and the list of keys a stage may set.
#include "scene/scene_reader.hpp"
#include "scene/scene_names.hpp"
#include "scene/scene_toml.hpp"

#include "contact/contact_param_table.hpp"
#include "scene/closest_key.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace dem2d::scene_detail {

void Reader::check_quantity(const Tbl& t, const std::string& k, const std::string& q) const {
  const std::string expected =
      "one of time, kinetic_energy, contacts, walls.<name>.angle|position_x|position_y|force_n|stress, "
      "grains.<i>.x|y|vx|vy";
  if (q == "time" || q == "kinetic_energy" || q == "contacts") return;
  const auto dot1 = q.find('.');
  const auto dot2 = dot1 == std::string::npos ? std::string::npos : q.find('.', dot1 + 1);
  if (dot2 == std::string::npos || q.find('.', dot2 + 1) != std::string::npos) {
    t.bad(k, expected + hint(q, {"time", "kinetic_energy", "contacts"}));
  }
  const std::string head = q.substr(0, dot1), mid = q.substr(dot1 + 1, dot2 - dot1 - 1),
                    tail = q.substr(dot2 + 1);
  if (head == "walls") {
    const std::vector<std::string> fields = {"angle", "position_x", "position_y", "force_n", "stress"};
    if (!find_named(s.walls, mid)) t.bad(k, "a wall name after 'walls.' (" + join(names_of(s.walls)) + ")" +
                                                hint(mid, names_of(s.walls)));
    if (std::find(fields.begin(), fields.end(), tail) == fields.end())
      t.bad(k, "walls." + mid + ".<one of " + join(fields) + ">" + hint(tail, fields));
    return;
  }
  if (head == "grains") {
    const std::vector<std::string> fields = {"x", "y", "vx", "vy"};
    char* end = nullptr;
    const long long i = std::strtoll(mid.c_str(), &end, 10);
    if (mid.empty() || *end != '\0') t.bad(k, "a grain index after 'grains.', e.g. grains.0.y");
    if (i < 0 || (grain_count_known() && i >= grain_count()))
      t.bad(k, "a grain index from 0 to " + std::to_string(grain_count() - 1) + " after 'grains.'");
    if (std::find(fields.begin(), fields.end(), tail) == fields.end())
      t.bad(k, "grains." + mid + ".<one of " + join(fields) + ">" + hint(tail, fields));
    return;
  }
  t.bad(k, expected + hint(head, {"walls", "grains"}));
}

// Flattens a stage's `set` table: quoted dotted keys ("materials.sand.mu_s" = 0.5) and
// nested tables (materials.sand.mu_s = 0.5 unquoted, which TOML turns into tables) both
// give the same dotted path.
void Reader::flatten_set(const toml::table& t, const std::string& prefix,
                         std::vector<std::pair<std::string, const toml::node*>>& out) const {
  for (auto&& [k, v] : t) {
    const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
    if (auto sub = v.as_table()) flatten_set(*sub, key, out);
    else out.emplace_back(key, &v);
  }
}

void Reader::read_stages() {
  Tbl top{c, root, ""};
  const toml::array* a = top.array("stages");
  const auto duration = top.num("duration");
  if (duration) top.require("duration", *duration >= 0, "a duration >= 0 in seconds");
  if (!a) {
    if (!duration)
      fail(c, &root, "no stage: give [[stages]] sections, or a top-level duration = <seconds> for one stage");
    StageSpec st;
    st.name = "main";
    st.end.duration = *duration;
    s.stages.push_back(st);
    return;
  }
  if (duration) top.bad("duration", "no top-level duration when [[stages]] are given (each stage has its own)");
  if (a->empty()) fail(c, a, "'stages' is empty: give at least one [[stages]]");
  const auto settable = settable_keys(s);
  // Values in force while the stages run, to check combinations (mu_k <= mu_s) as they change.
  std::vector<MaterialSpec> mats = s.materials;
  std::vector<WallSpec> walls = s.walls;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& et = element_table(c, *a, i, "stages");
    Tbl t{c, et, element_path("stages", et, i, true)};
    t.check_keys({"name", "duration", "until", "set", "ramp"});
    StageSpec st;
    if (auto n = t.str("name")) st.name = *n;
    else st.name = "stage" + std::to_string(i + 1);
    check_unique_name(t, "stage", st.name, names_of(s.stages));
    if (t.has("duration") == t.has("until"))
      fail(c, &et, "'" + t.path + "' needs exactly one of duration = <seconds> and until = { quantity = .., below|above = .. }");
    if (auto d = t.num("duration")) {
      t.require("duration", *d >= 0, "a duration >= 0 in seconds");
      st.end.duration = *d;
    }
    if (const toml::table* ut = t.table("until")) {
      Tbl u{c, *ut, t.path + ".until"};
      u.check_keys({"quantity", "below", "above", "max_duration"});
      if (auto q = u.str("quantity")) {
        check_quantity(u, "quantity", *q);
        st.end.quantity = *q;
      } else u.missing("quantity", "what to watch, e.g. \"kinetic_energy\" or \"walls.plate.angle\"");
      if (u.has("below") == u.has("above"))
        fail(c, ut, "'" + u.path + "' needs exactly one of below = <value> and above = <value>");
      if (auto v = u.num("below")) { st.end.compare = Compare::below; st.end.value = *v; }
      if (auto v = u.num("above")) { st.end.compare = Compare::above; st.end.value = *v; }
      if (auto v = u.num("max_duration")) {
        u.require("max_duration", *v >= 0, "a duration >= 0 in seconds (0: no limit)");
        st.end.max_duration = *v;
      }
    }
    if (const toml::table* set = t.table("set")) {
      std::vector<std::pair<std::string, const toml::node*>> items;
      flatten_set(*set, "", items);
      for (const auto& [key, node] : items) {
        const std::string kp = t.path + ".set";
        auto bad_key = [&](const std::string& why) {
          fail(c, node, "stage set key '" + key + "' in '" + kp + "': " + why);
        };
        if (std::find(settable.begin(), settable.end(), key) == settable.end()) {
          const std::string why = why_not_settable(key);
          if (!why.empty()) bad_key(why);
          const std::string h = closest_key(key, settable);
          bad_key("not a key a stage can set" + (h.empty() ? std::string(" (see docs/scenes.md, stages)") : " (did you mean '" + h + "'?)"));
        }
        for (const auto& ch : st.changes)
          if (ch.key() == key) bad_key("given twice");
        SettingChange ch(key, {});  // what the key names, read once (scene/setting_target.hpp)
        const bool vector = is_vector_key(ch.target);
        const bool motion = ch.target.scope == SettingScope::wall && ch.target.field == "motion";
        if (motion) {
          // Stored as the WallMotionKind code (0 fixed, 1 translate, 2 rotate, 3 servo), the
          // encoding world/build_world.cpp (apply_change) reads.
          const auto word = node->value<std::string>();
          const auto kind = word ? motion_names.find(*word) : std::nullopt;
          if (!kind)
            bad_key("value " + show(*node) + ": expected one of " + join(motion_names.words()) +
                    (word ? hint(*word, motion_names.words()) : std::string()));
          ch.values = {static_cast<double>(static_cast<int>(*kind))};
        } else if (vector) {
          const toml::array* arr = node->as_array();
          if (!arr || arr->size() != 2 || !(*arr)[0].is_number() || !(*arr)[1].is_number())
            bad_key("value " + show(*node) + ": expected an array of two numbers [x, y]");
          ch.values = {*(*arr)[0].value<double>(), *(*arr)[1].value<double>()};
        } else {
          if (!node->is_number()) bad_key("value " + show(*node) + ": expected a number, not " + type_name(*node));
          ch.values = {*node->value<double>()};
        }
        const std::string range = check_change(ch, mats, walls);
        if (!range.empty()) bad_key("value " + show(*node) + ": expected " + range);
        st.changes.push_back(ch);
      }
      if (const toml::array* ra = t.array("ramp")) {
        for (std::size_t k = 0; k < ra->size(); ++k) {
          const auto word = (*ra)[k].value<std::string>();
          const std::string what = "'" + t.path + ".ramp[" + std::to_string(k) + "]' = " + show((*ra)[k]);
          if (!word) fail(c, &(*ra)[k], what + ": expected the name of a gravity key of this stage's set");
          SettingChange* hit = nullptr;
          for (auto& ch : st.changes) if (ch.key() == *word) hit = &ch;
          std::vector<std::string> own;
          for (const auto& ch : st.changes) own.push_back(ch.key());
          if (!hit) fail(c, &(*ra)[k], what + ": expected a key of this stage's set (" + join(own) + ")" + hint(*word, own));
          const bool grav = hit->target.scope == SettingScope::gravity ||
                            (hit->target.scope == SettingScope::group && hit->target.field == "gravity");
          if (!grav) fail(c, &(*ra)[k], what + ": only gravity keys ramp (gravity, groups.<name>.gravity)");
          if (!(st.end.duration > 0))
            fail(c, &(*ra)[k], what + ": a ramp needs the stage's duration = <seconds> > 0 (it ramps over it)");
          hit->ramp = true;
        }
      }
      // Combinations after this stage's changes.
      for (const auto& m : mats)
        check_contact(c, set, "after the set of stage '" + st.name + "', materials." + m.name, m.contact);
      for (const auto& w : walls) {
        check_contact(c, set, "after the set of stage '" + st.name + "', walls." + w.name, w.contact);
        if (w.motion == WallMotionKind::servo && !(w.servo.direction.norm() > 0))
          fail(c, set, "after the set of stage '" + st.name + "', walls." + w.name +
                           ": motion = \"servo\" needs a servo direction: give [walls.servo] in the wall's table "
                           "or set walls." + w.name + ".servo.direction");
      }
    }
    if (t.has("ramp") && !t.table("set")) t.bad("ramp", "no ramp without a set = { ... } of this stage (it ramps keys of it)");
    s.stages.push_back(st);
  }
}

// The keys whose value is a vector [x, y].
bool Reader::is_vector_key(const SettingTarget& t) {
  return t.scope == SettingScope::gravity || (t.scope == SettingScope::group && t.field == "gravity") ||
         (t.scope == SettingScope::wall && (t.field == "velocity" || t.field == "servo.direction"));
}

// Why a well-formed key cannot be set by a stage, or "".
std::string Reader::why_not_settable(const std::string& key) const {
  if (key.compare(0, 10, "materials.") == 0 && key.size() > 8 && key.compare(key.size() - 8, 8, ".density") == 0)
    return "the density cannot change during a run (it sets the grains' masses)";
  return "";
}

// Range of a stage change, applied to the running copies; returns what was expected or "".
std::string Reader::check_change(SettingChange& ch, std::vector<MaterialSpec>& mats,
                                 std::vector<WallSpec>& walls) const {
  const SettingTarget& t = ch.target;
  const double v = ch.values[0];
  auto contact = [&](ContactParams& p) -> std::string {
    if (!t.row) return "";  // settable_keys lets no other key through
    if (!t.row->in_range(v)) return t.row->expected;
    // A stage's mu_s alone does not move mu_k (unlike in a table): the combination is
    // checked after all of the stage's changes, so lowering both in one stage is fine.
    t.row->ref(p) = v;
    return "";
  };
  if (t.scope == SettingScope::material) {
    for (auto& m : mats)
      if (m.name == t.name) return contact(m.contact);
    return "";
  }
  if (t.scope != SettingScope::wall) return "";
  for (auto& w : walls) {
    if (w.name != t.name) continue;
    const std::string& f = t.field;
    if (t.row) return contact(w.contact);
    if (f == "motion") w.motion = static_cast<WallMotionKind>(static_cast<int>(v));
    if (f == "servo.target_stress") return v >= 0 ? "" : "a compressive stress >= 0 in Pa";
    if (f == "servo.alpha") return v > 0 && v <= 1 ? "" : "a fraction in (0, 1]";
    if (f == "servo.max_speed") return v >= 0 ? "" : "a speed >= 0 in m/s";
    if (f == "servo.length") return v >= 0 ? "" : "a loaded length >= 0 in metres";
    if (f == "servo.direction") {
      const double n = std::hypot(ch.values[0], ch.values[1]);
      if (!(n > 0)) return "a non-zero direction [dx, dy]";
      ch.values = {ch.values[0] / n, ch.values[1] / n};  // stored normalised, like the wall's own
      w.servo.direction = Vec2(ch.values[0], ch.values[1]);
    }
    return "";
  }
  return "";
}

}  // namespace dem2d::scene_detail

namespace dem2d {

std::vector<std::string> settable_keys(const Scene& scene) {
  std::vector<std::string> out = {"gravity"};
  for (const auto& g : scene.groups) out.push_back("groups." + g.name + ".gravity");
  for (const auto& m : scene.materials)
    for (const auto& k : contact_param_keys()) out.push_back("materials." + m.name + "." + k);
  for (const auto& w : scene.walls) {
    for (const auto& k : contact_param_keys()) out.push_back("walls." + w.name + "." + k);
    // omega turns the wall about its pivot and velocity translates it, whatever its motion
    // was (world/build_world.cpp, apply_change); motion switches between the four kinds.
    for (const char* f : {"motion", "omega", "velocity"}) out.push_back("walls." + w.name + "." + f);
    for (const char* f : {"target_stress", "alpha", "max_speed", "length", "direction"})
      out.push_back("walls." + w.name + ".servo." + f);
  }
  return out;
}

}  // namespace dem2d
