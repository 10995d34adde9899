#include "validation/audit/comparison.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace dem2d::audit {

const char* verdict_word(Verdict v) {
  switch (v) {
    case Verdict::same: return "same";
    case Verdict::within: return "within";
    case Verdict::moved: return "MOVED";
    case Verdict::fail: return "FAIL";
    case Verdict::added: return "new";
    case Verdict::gone: return "GONE";
  }
  return "?";
}

bool is_failure(Verdict v) { return v == Verdict::moved || v == Verdict::fail || v == Verdict::gone; }

namespace {

bool same_bits(double a, double b) {
  if (std::isnan(a) && std::isnan(b)) return true;
  return std::memcmp(&a, &b, sizeof a) == 0;
}

}  // namespace

std::vector<Row> compare(const std::string& scope, const Baseline* base, const std::vector<Quantity>& now) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  std::vector<Row> rows;
  for (const auto& q : now) {
    Row r;
    r.scope = scope;
    r.name = q.name;
    r.unit = q.unit;
    r.now = q.value;
    const Quantity* b = base ? base->find(q.name) : nullptr;
    if (!b) {
      r.verdict = Verdict::added;
      r.band = q.band;
      r.band_origin = q.band_origin;
      r.ratio = 0;
      if (!q.pass) r.verdict = Verdict::fail;
      rows.push_back(r);
      continue;
    }
    r.baseline = b->value;
    r.band = b->band;  // the baseline's band: the scatter measured when the baseline was made
    r.band_origin = b->band_origin;
    if (r.unit.empty()) r.unit = b->unit;
    r.change = q.value - b->value;
    if (same_bits(q.value, b->value)) {
      r.verdict = Verdict::same;
      r.change = 0;
      r.ratio = 0;
    } else if (!std::isfinite(q.value) || !std::isfinite(b->value)) {
      r.verdict = Verdict::moved;
      r.ratio = inf;
    } else {
      const double c = std::fabs(r.change);
      r.ratio = b->band > 0 ? c / b->band : (c > 0 ? inf : 0.0);
      r.verdict = c <= b->band ? Verdict::within : Verdict::moved;
    }
    if (!q.pass) r.verdict = Verdict::fail;
    rows.push_back(r);
  }
  if (base)
    for (const auto& b : base->quantities) {
      const bool present = std::any_of(now.begin(), now.end(), [&](const Quantity& q) { return q.name == b.name; });
      if (present) continue;
      Row r;
      r.scope = scope;
      r.name = b.name;
      r.unit = b.unit;
      r.baseline = b.value;
      r.band = b.band;
      r.band_origin = b.band_origin;
      r.ratio = inf;
      r.verdict = Verdict::gone;
      rows.push_back(r);
    }
  return rows;
}

void sort_rows(std::vector<Row>& rows) {
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) {
    const bool fa = is_failure(a.verdict), fb = is_failure(b.verdict);
    if (fa != fb) return fa;
    const double ra = std::isnan(a.ratio) ? 0 : a.ratio, rb = std::isnan(b.ratio) ? 0 : b.ratio;
    if (ra != rb) return ra > rb;
    if (a.scope != b.scope) return a.scope < b.scope;
    return a.name < b.name;
  });
}

namespace {

std::string num(double v) {
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return fmt::format("{:.6g}", v);
}

std::string signed_num(double v) {
  if (std::isnan(v)) return "-";
  if (v == 0) return "0";
  return fmt::format("{:+.3g}", v);
}

std::string ratio_text(const Row& r) {
  if (r.verdict == Verdict::added || r.verdict == Verdict::gone) return "-";
  if (std::isinf(r.ratio)) return "inf";
  return fmt::format("{:.3g}", r.ratio);
}

}  // namespace

std::string format_table(const std::vector<Row>& rows, bool markdown) {
  std::string o;
  if (markdown) {
    o += "| quantity | baseline | now | change | band | change / band | verdict |\n|---|---|---|---|---|---|---|\n";
    for (const auto& r : rows) {
      const std::string unit = r.unit.empty() || r.unit == "-" ? "" : " " + r.unit;
      const bool bad = is_failure(r.verdict);
      o += fmt::format("| {}/{} | {} | {} | {} | {}{} | {} | {}{}{} |\n", r.scope, r.name, num(r.baseline), num(r.now),
                       signed_num(r.change), num(r.band), unit, ratio_text(r), bad ? "**" : "", verdict_word(r.verdict),
                       bad ? "**" : "");
    }
    return o;
  }
  std::size_t w = 8;
  for (const auto& r : rows) w = std::max(w, r.scope.size() + 1 + r.name.size());
  w = std::min<std::size_t>(w, 72);
  o += fmt::format("{:<{}}  {:>13} {:>13} {:>11} {:>11} {:>9}  {}\n", "quantity", w, "baseline", "now", "change", "band",
                   "chg/band", "verdict");
  for (const auto& r : rows)
    o += fmt::format("{:<{}}  {:>13} {:>13} {:>11} {:>11} {:>9}  {}\n", r.scope + "/" + r.name, w, num(r.baseline),
                     num(r.now), signed_num(r.change), num(r.band), ratio_text(r), verdict_word(r.verdict));
  return o;
}

}  // namespace dem2d::audit
