#include "measure/packing.hpp"
#include <cmath>
#include <limits>
#include <sstream>

namespace dem2d::measure {

double porosity(const Grains& g, const Box& box) {
  const double area = box.area();
  if (!(area > 0.0) || box.xmax <= box.xmin) {
    std::ostringstream m;
    m << "porosity: box [" << box.xmin << ", " << box.xmax << "] x [" << box.ymin << ", "
      << box.ymax << "] has area " << area << "; expected xmax > xmin and ymax > ymin";
    throw InputError(m.str());
  }
  double solid = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (box.contains(Vec2(g.x[i], g.y[i]))) solid += pi * g.r[i] * g.r[i];
  return 1.0 - solid / area;
}

double void_ratio(double porosity) { return porosity / (1.0 - porosity); }

Coordination coordination(const std::vector<ContactRecord>& contacts, std::size_t n_grains) {
  std::vector<std::size_t> all(n_grains, 0), grain_ends(n_grains, 0);
  auto check = [&](index_t k) {
    if (k < 0 || static_cast<std::size_t>(k) >= n_grains) {
      std::ostringstream m;
      m << "coordination: a contact names grain " << k << "; expected 0 <= index < "
        << n_grains << " (the number of grains given)";
      throw InputError(m.str());
    }
  };
  std::size_t nc = 0;
  for (const auto& c : contacts) {
    check(c.i);
    ++all[c.i];
    if (c.is_wall()) continue;
    check(c.j);
    ++all[c.j];
    ++grain_ends[c.i];
    ++grain_ends[c.j];
    ++nc;
  }
  Coordination out;
  out.n_contacts = nc;
  out.z = n_grains > 0 ? 2.0 * nc / static_cast<double>(n_grains) : 0.0;
  std::size_t rattlers = 0, ends = 0;
  for (std::size_t k = 0; k < n_grains; ++k) {
    if (all[k] < 2)
      ++rattlers;
    else
      ends += grain_ends[k];
  }
  out.n_rattlers = rattlers;
  const std::size_t held = n_grains - rattlers;
  out.z_mechanical = held > 0 ? static_cast<double>(ends) / static_cast<double>(held) : 0.0;
  return out;
}

Strains strains(double h0, double w0, double h, double w) {
  if (!(h0 > 0.0) || !(w0 > 0.0)) {
    std::ostringstream m;
    m << "strains: initial height h0 = " << h0 << " m and width w0 = " << w0
      << " m; expected both positive";
    throw InputError(m.str());
  }
  return {(h0 - h) / h0, (w0 - w) / w0, 1.0 - (h * w) / (h0 * w0)};
}

double unbalanced_force_ratio(const Grains& g, const std::vector<ContactRecord>& contacts) {
  double grain_mean = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i) grain_mean += std::hypot(g.fx[i], g.fy[i]);
  if (g.size() > 0) grain_mean /= static_cast<double>(g.size());
  double contact_mean = 0.0;
  for (const auto& c : contacts) contact_mean += std::hypot(c.fn, c.ft);
  if (!contacts.empty()) contact_mean /= static_cast<double>(contacts.size());
  if (contact_mean > 0.0) return grain_mean / contact_mean;
  return grain_mean > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

double unbalanced_force_ratio_loaded(const Grains& g, const std::vector<ContactRecord>& contacts) {
  std::vector<char> touched(g.size(), 0);
  for (const auto& c : contacts) {
    touched[std::size_t(c.i)] = 1;
    if (!c.is_wall()) touched[std::size_t(c.j)] = 1;
  }
  double grain_sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < g.size(); ++i)
    if (touched[i]) {
      grain_sum += std::hypot(g.fx[i], g.fy[i]);
      ++n;
    }
  double contact_mean = 0.0;
  for (const auto& c : contacts) contact_mean += std::hypot(c.fn, c.ft);
  if (!contacts.empty()) contact_mean /= static_cast<double>(contacts.size());
  const double grain_mean = n > 0 ? grain_sum / static_cast<double>(n) : 0.0;
  if (contact_mean > 0.0) return grain_mean / contact_mean;
  return grain_mean > 0.0 ? std::numeric_limits<double>::infinity() : 0.0;
}

double kinetic_energy(const Grains& g) {
  double e = 0.0;
  for (std::size_t i = 0; i < g.size(); ++i)
    e += 0.5 * g.mass[i] * (g.vx[i] * g.vx[i] + g.vy[i] * g.vy[i]) +
         0.5 * g.inertia[i] * g.omega[i] * g.omega[i];
  return e;
}

}  // namespace dem2d::measure
