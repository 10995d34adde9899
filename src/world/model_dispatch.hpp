// Turns the scene's runtime choice of laws into template arguments, once, outside the loop
// (miniMD style). f is called with a value of type ContactModel<...>.
#pragma once
#include "contact/contact_model.hpp"
#include "world/world.hpp"

namespace dem2d {

namespace detail {
template <bool Clip, class T, class F>
void with_rolling(RollingLawKind r, RollingLeverKind lever, F&& f) {
  switch (r) {
    case RollingLawKind::none: f(ContactModel<Clip, T, RollingNone>{}); return;
    case RollingLawKind::viscous: f(ContactModel<Clip, T, RollingViscous>{}); return;
    case RollingLawKind::shifted_normal:
      if (lever == RollingLeverKind::own) f(ContactModel<Clip, T, RollingShiftedNormal<LeverOwn>>{});
      else f(ContactModel<Clip, T, RollingShiftedNormal<LeverHarmonic>>{});
      return;
    case RollingLawKind::shifted_normal_literal:
      if (lever == RollingLeverKind::own) f(ContactModel<Clip, T, RollingShiftedNormalLiteral<LeverOwn>>{});
      else f(ContactModel<Clip, T, RollingShiftedNormalLiteral<LeverHarmonic>>{});
      return;
  }
}
template <bool Clip, class F>
void with_tangential(TangentialLawKind t, RollingLawKind r, RollingLeverKind lever, F&& f) {
  switch (t) {
    case TangentialLawKind::none: with_rolling<Clip, TangentialNone>(r, lever, f); return;
    case TangentialLawKind::coulomb: with_rolling<Clip, TangentialCoulomb>(r, lever, f); return;
    case TangentialLawKind::visco_plastic: with_rolling<Clip, TangentialViscoPlastic>(r, lever, f); return;
    case TangentialLawKind::visco_elastic: with_rolling<Clip, TangentialViscoElastic>(r, lever, f); return;
    case TangentialLawKind::stick_slip: with_rolling<Clip, TangentialStickSlip>(r, lever, f); return;
  }
}
}  // namespace detail

// The unclipped normal force exists to verify the textbook formula (verification/
// normal_collision_restitution.cpp); it is built only with the frictionless, rolling-free
// model, which keeps the instantiations at 21.
template <class F>
void with_model(const World& w, F&& f) {
  if (w.clip_normal) {
    detail::with_tangential<true>(w.tangential, w.rolling, w.rolling_lever, f);
    return;
  }
  if (w.tangential != TangentialLawKind::none || w.rolling != RollingLawKind::none)
    throw InputError("model.clip_normal = false is offered for the verification of the unclipped formula only, "
                     "with model.tangential = \"none\" and model.rolling = \"none\"");
  f(ContactModel<false, TangentialNone, RollingNone>{});
}

}  // namespace dem2d
