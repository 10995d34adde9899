#include "validation/audit/band_rules.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace dem2d::audit {

namespace {

// A band needs no more digits than the scatter it stands for has.
double round3(double b) { return b > 0 && std::isfinite(b) ? std::stod(fmt::format("{:.3g}", b)) : b; }

// A rerun check of the study: family ("rate_check", "eps_check"), the quantity it covers, the
// difference, whether it is relative (in %), and its unit.
struct CheckDiff {
  std::string family, stem;
  double diff = 0;
  bool relative = false;
  std::string unit, note;
};

const char* family_words(const std::string& f) {
  return f == "rate_check" ? "half the strain rate" : "half the time step";
}

bool ends_with(const std::string& s, const std::string& e) {
  return s.size() >= e.size() && s.compare(s.size() - e.size(), e.size(), e) == 0;
}

std::string first_word(const std::string& u) { return u.substr(0, u.find(' ')); }

bool is_check_metric(const std::string& name, CheckDiff* out) {
  for (const char* fam : {"rate_check", "eps_check"}) {
    const std::string p = std::string(fam) + "_";
    if (name.rfind(p, 0) != 0) continue;
    std::string rest = name.substr(p.size());
    bool rel = false;
    if (ends_with(rest, "_rel_diff")) {
      rel = true;
      rest.resize(rest.size() - 9);
    } else if (ends_with(rest, "_diff")) {
      rest.resize(rest.size() - 5);
    } else {
      continue;
    }
    if (rest.empty()) continue;
    if (out) {
      out->family = fam;
      out->stem = rest;
      out->relative = rel;
    }
    return true;
  }
  return false;
}

}  // namespace

std::vector<Quantity> study_quantities(const std::vector<study::Metric>& metrics) {
  std::vector<CheckDiff> checks;
  for (const auto& m : metrics) {
    CheckDiff c;
    if (is_check_metric(m.name, &c) && std::isfinite(m.value)) {
      c.diff = m.value;
      c.unit = m.unit;
      c.note = m.note;
      checks.push_back(c);
    }
  }
  std::vector<Quantity> out;
  for (const auto& m : metrics) {
    Quantity q;
    q.name = m.name;
    q.value = m.value;
    q.unit = m.unit;
    const double mag = std::isfinite(m.value) ? std::fabs(m.value) : 0.0;
    if (is_check_metric(m.name, nullptr)) {
      q.band = round3(std::max(mag, default_floor));
      q.band_kind = "check_size";
      q.band_origin = "a check's own difference: it may move by as much as it measures";
      out.push_back(q);
      continue;
    }
    // the longest stem that names this metric
    std::size_t best = 0;
    for (const auto& c : checks)
      if ((m.name == c.stem || m.name.rfind(c.stem + "_", 0) == 0) && (c.relative || first_word(c.unit) == first_word(m.unit)))
        best = std::max(best, c.stem.size());
    double band = 0;
    std::string origin;
    if (best > 0) {
      for (const auto& c : checks) {
        if (c.stem.size() != best || !(m.name == c.stem || m.name.rfind(c.stem + "_", 0) == 0)) continue;
        if (!c.relative && first_word(c.unit) != first_word(m.unit)) continue;
        const double b = c.relative ? std::fabs(c.diff) / 100.0 * mag : std::fabs(c.diff);
        band = std::max(band, b);
        const std::string unit = c.relative ? " %" : (c.unit.empty() || c.unit == "-" ? "" : " " + c.unit);
        origin += fmt::format("{}{} changes {} by {:+.3g}{}{}", origin.empty() ? "" : "; ", family_words(c.family), c.stem,
                              c.diff, unit, c.note.empty() ? "" : " (" + c.note + ")");
      }
      q.band = round3(std::max(band, default_floor));
      q.band_kind = "checks";
      q.band_origin = origin + "; the band is the largest";
    } else {
      q.band = round3(std::max(default_fraction * mag, default_floor));
      q.band_kind = "default";
      q.band_origin = fmt::format("default: {:g} % of the value (no rate or time-step check of the study covers it)",
                                  100 * default_fraction);
    }
    out.push_back(q);
  }
  return out;
}

Quantity ensemble_quantity(Quantity q, double sd, int samples, const std::string& source) {
  if (!(sd > 0) || samples < 2 || !std::isfinite(q.value)) return q;
  const double b = round3(ensemble_band_sds * sd);
  const bool floor = q.band > b;
  q.band_origin = fmt::format("{:g} x the seed-to-seed sd {:.4g} {} of {} samples ({}){}", ensemble_band_sds, sd, q.unit,
                              samples, source,
                              floor ? fmt::format("; the paired band is larger and is kept: {}", q.band_origin) : "");
  q.band = std::max(q.band, b);
  q.band_kind = "ensemble_sd";
  q.sd = sd;
  q.samples = samples;
  return q;
}

Quantity verification_quantity(const std::string& case_name, const verify::Result& r) {
  Quantity q;
  q.name = case_name + "/" + r.quantity;
  q.value = r.value;
  q.reference = r.reference;
  q.tolerance = r.tolerance;
  q.absolute = r.absolute;
  q.pass = r.pass;
  q.band = round3(r.absolute ? r.tolerance : r.tolerance * std::fabs(r.reference));
  q.band_kind = "tolerance";
  q.band_origin = r.absolute ? fmt::format("stated tolerance {:g} (absolute)", r.tolerance)
                             : fmt::format("stated tolerance {:g} x |reference {:.6g}|", r.tolerance, r.reference);
  return q;
}

}  // namespace dem2d::audit
