// Average (Love-Weber) stress of a set of contacts, its principal values and the mobilised
// friction angle. Compression positive (soil mechanics), as in the thesis.
#pragma once
#include "core/contact_record.hpp"
#include "core/types.hpp"
#include <vector>

namespace dem2d::measure {

// Love-Weber average stress, thesis eq. 4.7: sigma = (1/A) sum_c f_c (x) l_c, i.e.
// sigma_ij = (1/A) sum f_i l_j, with f_c the force exerted BY i ON j (for a wall contact, by
// the grain on the wall) and l_c the branch vector. Compression positive. Grain-grain contacts
// are counted once with the full branch; wall contacts through their branch from the grain
// centre to the contact point (the Love-Weber sum over each grain's contacts). For a set of
// grains in force and moment balance the sum then equals the boundary term
// sum_wall x_c (x) f_c, so the average over the wall-enclosed area equals the wall tractions.
// symmetrise=true returns (sigma + sigma^T)/2 (needed when rolling torques act).
// Throws InputError if area <= 0.
Mat2 average_stress(const std::vector<ContactRecord>& contacts, double area,
                    bool include_walls = true, bool symmetrise = false);

// An axis-aligned measurement box. Bounds are closed (a point on the edge is inside), so that
// wall contacts, whose points lie on the wall lines, belong to the box the walls enclose.
struct Box {
  double xmin, xmax, ymin, ymax;
  double area() const { return (xmax - xmin) * (ymax - ymin); }
  bool contains(const Vec2& p) const {
    return p.x() >= xmin && p.x() <= xmax && p.y() >= ymin && p.y() <= ymax;
  }
};

// Contacts whose contact point lies in the box.
std::vector<ContactRecord> contacts_in(const std::vector<ContactRecord>& contacts,
                                       const Box& box);

// Principal stresses of the symmetric part of sigma: s1 >= s2 (compression +),
// p = (s1 + s2)/2, q = s1 - s2, angle_deg the direction of s1 to the x axis in [0, 180).
struct StressInvariants {
  double s1, s2, p, q, angle_deg;
};
StressInvariants invariants(const Mat2& sigma);

// Mobilised friction angle asin((s1 - s3)/(s1 + s3)) in degrees, thesis eq. 1.6.
// Undefined (returns NaN) when s1 + s3 <= 0, i.e. without a compressive mean stress.
double mobilised_friction_deg(double s1, double s3);

}  // namespace dem2d::measure
