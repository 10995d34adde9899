#include "run/checkpoint_columns.hpp"
#include "contact/contact_param_table.hpp"
#include <algorithm>
#include <fmt/format.h>
#include <stdexcept>

namespace dem2d {

namespace {

std::string join(const std::vector<std::string>& v) { return v.empty() ? "none" : fmt::format("{}", fmt::join(v, ", ")); }

}  // namespace

void NamedRows::add_row(const std::vector<std::pair<std::string, double>>& row) {
  if (columns.empty()) {
    for (const auto& [name, v] : row) {
      if (std::find(columns.begin(), columns.end(), name) != columns.end())
        throw std::logic_error("checkpoint table: column '" + name + "' given twice");
      columns.push_back(name);
    }
  }
  if (row.size() != columns.size()) throw std::logic_error("checkpoint table: a row of another width");
  for (std::size_t k = 0; k < row.size(); ++k) {
    if (row[k].first != columns[k]) throw std::logic_error("checkpoint table: a row with other columns");
    values.push_back(row[k].second);
  }
}

double NamedRows::at(std::size_t row, const std::string& column) const {
  const auto it = std::find(columns.begin(), columns.end(), column);
  if (it == columns.end())
    throw InputError(fmt::format("checkpoint table has no column '{}' (its columns: {})", column, join(columns)));
  return values[row * columns.size() + std::size_t(it - columns.begin())];
}

void write_named_rows(h5::File& f, const std::string& path, const NamedRows& t) {
  f.write(path, t.values, t.columns.size());
  f.set_attr(path, "columns", fmt::format("{}", fmt::join(t.columns, ",")));
}

NamedRows read_named_rows(const h5::File& f, const std::string& path, const std::vector<std::string>& expected) {
  if (!f.has_attr(path, "columns"))
    throw InputError(fmt::format("'{}': dataset '{}' has no attribute 'columns' naming its columns (expected {}): "
                                 "it was not written by this version of dem2d; resume it with the version that "
                                 "wrote it, or start the run again",
                                 f.path(), path, join(expected)));
  NamedRows t;
  t.columns = f.series_columns(path);  // the "columns" attribute, split at the commas
  std::vector<std::string> missing, unknown, twice;
  for (const auto& e : expected)
    if (std::find(t.columns.begin(), t.columns.end(), e) == t.columns.end()) missing.push_back(e);
  for (std::size_t k = 0; k < t.columns.size(); ++k) {
    const auto& c = t.columns[k];
    if (std::find(expected.begin(), expected.end(), c) == expected.end()) unknown.push_back(c);
    else if (std::find(t.columns.begin(), t.columns.begin() + std::ptrdiff_t(k), c) != t.columns.begin() + std::ptrdiff_t(k))
      twice.push_back(c);
  }
  if (!missing.empty() || !unknown.empty() || !twice.empty())
    throw InputError(fmt::format("'{}': dataset '{}' has the columns {}, expected {} in any order (missing: {}; not "
                                 "known here: {}; named twice: {}): it cannot be read by name",
                                 f.path(), path, join(t.columns), join(expected), join(missing), join(unknown),
                                 join(twice)));
  const auto d = f.dims(path);
  const std::size_t cols = d.size() == 2 ? d[1] : 1;
  if (cols != t.columns.size())
    throw InputError(fmt::format("'{}': dataset '{}' has {} columns, its attribute 'columns' names {}", f.path(), path,
                                 cols, t.columns.size()));
  t.values = f.read_doubles(path);
  return t;
}

NamedRows contact_param_rows(const std::vector<ContactParams>& ps) {
  NamedRows t;
  for (const auto& p : ps) {
    std::vector<std::pair<std::string, double>> row;
    for (const auto& r : contact_param_table()) row.emplace_back(r.key, r.get(p));
    t.add_row(row);
  }
  if (ps.empty()) t.columns = contact_param_keys();
  return t;
}

ContactParams contact_params_at(const NamedRows& t, std::size_t row) {
  ContactParams p;
  for (const auto& r : contact_param_table()) r.ref(p) = t.at(row, r.key);
  return p;
}

NamedRows wall_rows(const World& w) {
  NamedRows t;
  for (std::size_t q = 0; q < w.walls.size(); ++q) {
    const Wall& wl = w.walls[q];
    const Vec2 a_ref = w.wall_a_ref.empty() ? Vec2::Zero() : w.wall_a_ref[q];
    const Vec2 b_ref = w.wall_b_ref.empty() ? Vec2::Zero() : w.wall_b_ref[q];
    std::vector<std::pair<std::string, double>> row = {
        {"a_x", wl.a.x()}, {"a_y", wl.a.y()}, {"b_x", wl.b.x()}, {"b_y", wl.b.y()},
        {"a0_x", wl.a0.x()}, {"a0_y", wl.a0.y()}, {"b0_x", wl.b0.x()}, {"b0_y", wl.b0.y()},
        {"angle", wl.angle}, {"omega", wl.omega}, {"velocity_x", wl.velocity.x()}, {"velocity_y", wl.velocity.y()},
        {"motion", double(int(wl.motion))},
        {"servo.target_stress", wl.servo.target_stress}, {"servo.alpha", wl.servo.alpha},
        {"servo.max_speed", wl.servo.max_speed}, {"servo.length", wl.servo.length},
        {"servo.direction_x", wl.servo.direction.x()}, {"servo.direction_y", wl.servo.direction.y()},
        {"work", wl.work},
        {"a_ref_x", a_ref.x()}, {"a_ref_y", a_ref.y()}, {"b_ref_x", b_ref.x()}, {"b_ref_y", b_ref.y()}};
    for (const auto& r : contact_param_table()) row.emplace_back(r.key, r.get(wl.params));
    t.add_row(row);
  }
  return t;
}

void set_walls(World& w, const NamedRows& t) {
  w.wall_a_ref.resize(w.walls.size());
  w.wall_b_ref.resize(w.walls.size());
  for (std::size_t q = 0; q < w.walls.size() && q < t.rows(); ++q) {
    auto v = [&](const char* c) { return t.at(q, c); };
    Wall& wl = w.walls[q];
    wl.a = Vec2(v("a_x"), v("a_y")); wl.b = Vec2(v("b_x"), v("b_y"));
    wl.a0 = Vec2(v("a0_x"), v("a0_y")); wl.b0 = Vec2(v("b0_x"), v("b0_y"));
    wl.angle = v("angle"); wl.omega = v("omega"); wl.velocity = Vec2(v("velocity_x"), v("velocity_y"));
    wl.motion = WallMotionKind(int(v("motion")));
    wl.servo.target_stress = v("servo.target_stress"); wl.servo.alpha = v("servo.alpha");
    wl.servo.max_speed = v("servo.max_speed"); wl.servo.length = v("servo.length");
    wl.servo.direction = Vec2(v("servo.direction_x"), v("servo.direction_y"));
    wl.work = v("work");
    wl.params = contact_params_at(t, q);
    w.wall_a_ref[q] = Vec2(v("a_ref_x"), v("a_ref_y")); w.wall_b_ref[q] = Vec2(v("b_ref_x"), v("b_ref_y"));
  }
}

}  // namespace dem2d
