// The contact laws a run chooses from (docs/model.md), and their names: the words of a scene
// file's [model] table (docs/scenes.md) and of the output file's attributes. The solver
// dispatches on these (world/model_dispatch.hpp); the scene reader only spells them.
#pragma once
#include <optional>
#include <string>

namespace dem2d {

// Tangential laws: thesis Tables 3.1-3.3 (contact/tangential_*.hpp).
enum class TangentialLawKind { none, coulomb, visco_plastic, visco_elastic, stick_slip };
// Rolling resistance: none, viscous (thesis eq. 2.17), shifted normal (thesis eq. 4.5-4.6) as
// an elastic-plastic rolling spring capped at lambda Fn, and eq. 4.5 read literally
// (-lambda Fn sign(w'), no history; a reading to measure, not a default).
enum class RollingLawKind { none, viscous, shifted_normal, shifted_normal_literal };
// The lever radius of the shifted-normal law for two grains (contact/rolling_shifted_normal.hpp).
enum class RollingLeverKind { harmonic, own };

template <class E>
struct KindName {
  const char* name;
  E kind;
};

// In the order docs/scenes.md lists them; messages list the valid words in this order.
inline constexpr KindName<TangentialLawKind> tangential_law_names[] = {
    {"none", TangentialLawKind::none},
    {"coulomb", TangentialLawKind::coulomb},
    {"visco_plastic", TangentialLawKind::visco_plastic},
    {"visco_elastic", TangentialLawKind::visco_elastic},
    {"stick_slip", TangentialLawKind::stick_slip}};
inline constexpr KindName<RollingLawKind> rolling_law_names[] = {
    {"none", RollingLawKind::none},
    {"viscous", RollingLawKind::viscous},
    {"shifted_normal", RollingLawKind::shifted_normal},
    {"shifted_normal_literal", RollingLawKind::shifted_normal_literal}};
inline constexpr KindName<RollingLeverKind> rolling_lever_names[] = {
    {"harmonic", RollingLeverKind::harmonic},
    {"own", RollingLeverKind::own}};

template <class E, std::size_t N>
std::string kind_name(const KindName<E> (&names)[N], E k) {
  for (const auto& n : names)
    if (n.kind == k) return n.name;
  return "?";
}
template <class E, std::size_t N>
std::optional<E> kind_of_name(const KindName<E> (&names)[N], const std::string& word) {
  for (const auto& n : names)
    if (word == n.name) return n.kind;
  return std::nullopt;
}

inline std::string to_string(TangentialLawKind k) { return kind_name(tangential_law_names, k); }
inline std::string to_string(RollingLawKind k) { return kind_name(rolling_law_names, k); }
inline std::string to_string(RollingLeverKind k) { return kind_name(rolling_lever_names, k); }

}  // namespace dem2d
