// A straight wall segment with end caps. Grains touch it on either side: the contact normal
// points from the grain centre to the closest point of the segment, so an end point acts as
// a cap of zero radius: the normal turns continuously as a grain passes the end.
#pragma once
#include "contact/contact_params.hpp"
#include "core/types.hpp"
#include "scene/scene.hpp"
#include <string>
#include <vector>

namespace dem2d {

struct Wall {
  std::string name;
  Vec2 a = Vec2::Zero(), b = Vec2::Zero();    // current end points
  Vec2 a0 = Vec2::Zero(), b0 = Vec2::Zero();  // end points at angle 0 (rotation reference)
  ContactParams params;
  WallMotionKind motion = WallMotionKind::fixed;
  std::vector<VelocityPiece> pieces;  // translate
  Vec2 pivot = Vec2::Zero();
  double omega = 0.0;   // rotate: angular speed [rad/s]
  double angle = 0.0;   // rotate: angle turned so far [rad]
  ServoSpec servo;
  Vec2 velocity = Vec2::Zero();  // current translation velocity (translate, servo)

  // Loads received from the grains in the last step (reaction of the contact forces).
  Vec2 force = Vec2::Zero();
  double moment_a = 0.0;     // moment of those forces about end point a (z component)
  int n_contacts = 0;
  double work = 0.0;         // work done by the wall on the grains so far [J/m]

  Vec2 unit() const { return (b - a).normalized(); }
  double length() const { return (b - a).norm(); }
  // Normal force component along the wall's unit normal (-t_y, t_x), and where it acts.
  Vec2 normal() const { const Vec2 t = unit(); return Vec2(-t.y(), t.x()); }
  double normal_force() const { return force.dot(normal()); }
  Vec2 point_of_application() const {
    const Vec2 t = unit();
    // moment about a of a force F at a + s t is s (t x F); solve s = M / (t x F)
    const double txf = t.x() * force.y() - t.y() * force.x();
    return std::abs(txf) > 0 ? Vec2(a + (moment_a / txf) * t) : Vec2(0.5 * (a + b));
  }
  // Velocity of the wall's material point at p (translation plus rotation about the pivot).
  Vec2 velocity_at(const Vec2& p) const {
    if (motion == WallMotionKind::rotate) return omega * Vec2(-(p.y() - pivot.y()), p.x() - pivot.x());
    return velocity;
  }
};

// Closest point of segment [a, b] to c.
inline Vec2 closest_on_segment(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a;
  const double l2 = ab.squaredNorm();
  double s = l2 > 0 ? (c - a).dot(ab) / l2 : 0.0;
  s = s < 0 ? 0 : (s > 1 ? 1 : s);
  return a + s * ab;
}

}  // namespace dem2d
