// Scene file: the [[walls]] tables, their motion (fixed, translate with a schedule, rotate, servo)
// and their servo table.
#include "scene/scene_reader.hpp"
#include "scene/scene_names.hpp"

#include "contact/contact_param_table.hpp"

#include <string>
#include <vector>

namespace dem2d::scene_detail {

void Reader::read_servo(const Tbl& wt, WallSpec& w) {
  const toml::table* st = wt.table("servo");
  if (!st) wt.missing("servo", "a [walls.servo] table with target_stress and direction, for motion = \"servo\"");
  Tbl t{c, *st, wt.path + ".servo"};
  t.check_keys({"target_stress", "direction", "alpha", "max_speed", "length", "between"});
  if (auto v = t.num("target_stress")) {
    t.require("target_stress", *v >= 0, "a compressive stress >= 0 in Pa");
    w.servo.target_stress = *v;
  } else t.missing("target_stress", "the normal stress to hold, in Pa");
  if (auto d = t.vec2("direction", "[dx, dy], the direction the wall moves to push inwards")) {
    t.require("direction", d->norm() > 0, "a non-zero direction [dx, dy]");
    w.servo.direction = d->normalized();
  } else t.missing("direction", "[dx, dy], the direction the wall moves to push inwards");
  if (auto v = t.num("alpha")) {
    t.require("alpha", *v > 0 && *v <= 1, "a fraction in (0, 1] of the force error removed per step");
    w.servo.alpha = *v;
  }
  if (auto v = t.num("max_speed")) {
    t.require("max_speed", *v >= 0, "a speed >= 0 in m/s (0 holds the wall still)");
    w.servo.max_speed = *v;
  }
  if (auto v = t.num("length")) {
    t.require("length", *v >= 0, "a loaded length >= 0 in metres (0: the segment length)");
    w.servo.length = *v;
  }
  if (const toml::array* b = t.array("between")) {
    if (b->size() != 2 || !(*b)[0].is_string() || !(*b)[1].is_string())
      t.bad("between", "the names of two walls, [\"left\", \"right\"]");
    w.servo.between = {*(*b)[0].value<std::string>(), *(*b)[1].value<std::string>()};
    if (w.servo.length > 0) t.bad("between", "no 'between' when 'length' is given (use one of them)");
  }
}

void Reader::read_walls() {
  const toml::array* a = Tbl{c, root, ""}.array("walls");
  if (!a) return;
  for (std::size_t i = 0; i < a->size(); ++i) {
    const toml::table& et = element_table(c, *a, i, "walls");
    Tbl t{c, et, element_path("walls", et, i, true)};
    std::vector<std::string> keys = {"name", "a", "b", "material", "motion", "velocity", "pivot",
                                     "omega", "servo"};
    keys.insert(keys.end(), contact_param_keys().begin(), contact_param_keys().end());
    t.check_keys(keys);
    WallSpec w;
    if (auto n = t.str("name")) w.name = *n;
    else t.missing("name", "the wall's name, used by probes, stages and servo.between");
    check_unique_name(t, "wall", w.name, names_of(s.walls));
    if (auto p = t.vec2("a", "[x, y] in metres")) w.a = *p;
    else t.missing("a", "first end point [x, y] in metres");
    if (auto p = t.vec2("b", "[x, y] in metres")) w.b = *p;
    else t.missing("b", "second end point [x, y] in metres");
    if (!((w.b - w.a).norm() > 0)) t.bad("b", "an end point different from a = [" +
                                              fmt_double(w.a.x()) + ", " + fmt_double(w.a.y()) +
                                              "] (a wall segment of non-zero length)");
    if (auto m = t.str("material")) w.contact = material_ref(t, "material", *m)->contact;
    else if (!t.has("kn"))
      t.missing("kn", "normal stiffness in N/m per m, or material = \"name\" to copy a material's contact keys");
    read_contact(t, w.contact);
    check_contact(c, &et, t.path, w.contact);

    if (auto m = read_enum(t, "motion", motion_names)) w.motion = *m;
    const std::string mname = motion_names.name(w.motion);
    auto only_for = [&](const std::string& k, WallMotionKind kind) {
      if (t.has(k) && w.motion != kind)
        t.bad(k, "no '" + k + "' unless motion = \"" + motion_names.name(kind) + "\" (this wall is \"" +
                     mname + "\")");
    };
    // The initial motion's own keys. `pivot` and `servo` may also be given on a wall that a
    // stage later turns (walls.<name>.omega) or puts under servo control (walls.<name>.motion).
    only_for("velocity", WallMotionKind::translate);
    only_for("omega", WallMotionKind::rotate);

    if (w.motion == WallMotionKind::translate) {
      const toml::array* v = t.array("velocity");
      if (!v) t.missing("velocity", "[vx, vy] in m/s, or [[t_start, vx, vy], ...] for a schedule");
      if (v->size() == 2 && (*v)[0].is_number()) {
        w.velocity.push_back({0.0, *t.vec2("velocity", "[vx, vy] in m/s")});
      } else {
        const std::string expected = "[vx, vy] in m/s, or [[t_start, vx, vy], ...] with t_start >= 0 increasing";
        if (v->empty()) t.bad("velocity", expected);
        for (std::size_t k = 0; k < v->size(); ++k) {
          const toml::array* piece = (*v)[k].as_array();
          if (!piece || piece->size() != 3 || !(*piece)[0].is_number() || !(*piece)[1].is_number() ||
              !(*piece)[2].is_number())
            t.bad("velocity", expected);
          VelocityPiece p;
          p.t_start = *(*piece)[0].value<double>();
          p.velocity = Vec2(*(*piece)[1].value<double>(), *(*piece)[2].value<double>());
          if (p.t_start < 0 || (!w.velocity.empty() && !(p.t_start > w.velocity.back().t_start)))
            t.bad("velocity", expected);
          w.velocity.push_back(p);
        }
      }
    }
    w.pivot = 0.5 * (w.a + w.b);  // default: the middle of the segment
    if (auto p = t.vec2("pivot", "[x, y] in metres")) w.pivot = *p;
    if (auto o = t.num("omega")) w.omega = *o;
    if (w.motion == WallMotionKind::servo || t.has("servo")) read_servo(t, w);
    s.walls.push_back(w);
  }
  // servo.between names walls that may come later in the file.
  for (std::size_t i = 0; i < s.walls.size(); ++i) {
    const WallSpec& w = s.walls[i];
    if (w.servo.between.empty()) continue;
    const toml::table& et = *(*a)[i].as_table();
    Tbl t{c, *et.get("servo")->as_table(), "walls." + w.name + ".servo"};
    for (const auto& other : w.servo.between) {
      if (other == w.name) t.bad("between", "two walls other than this one");
      if (!find_named(s.walls, other))
        t.bad("between", "the names of two walls (" + join(names_of(s.walls)) + ")" +
                             hint(other, names_of(s.walls)));
    }
    if (w.servo.between[0] == w.servo.between[1]) t.bad("between", "two different walls");
  }
}

index_t Reader::wall_index_ref(const Tbl& t, const std::string& k, const std::string& name,
                               const toml::node* at) const {
  for (std::size_t w = 0; w < s.walls.size(); ++w)
    if (s.walls[w].name == name) return static_cast<index_t>(w);
  const auto all = names_of(s.walls);
  fail(c, at, "key '" + t.kp(k) + "' names wall '" + name + "': expected the name of a wall (" +
                  (all.empty() ? std::string("none is defined") : join(all)) + ")" + hint(name, all));
}

}  // namespace dem2d::scene_detail
