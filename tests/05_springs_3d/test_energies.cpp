// Chapter 5, energies: a particle's kinetic energy with its mass matrix (eq. 5.2), the spring's
// length (eq. 5.3) and potential (eq. 5.4), and gravity's potential (eq. 5.8). Closed forms
// written in the test, and the invariants the article asks of a spring energy: zero only at the
// rest length, unchanged by a rigid motion.
#include "compare.h"
#include "graded.h"
#include "same_answer.h"
#include "spring_cases.h"
#include "springs_3d.h"

#include <algorithm>
#include <cmath>
#include <string>

using wb::test::fmt;
using wb::test::agree_rel;
using wb::test::near_rel;
using wb::test::same_answer_twice;

namespace {
// The hint for a length l of dx that came out wrong: names the dropped z when that is what came.
std::string length_hint(const Eigen::Vector3d& dx, double l) {
  if (dx[2] != 0 && std::abs(l - std::hypot(dx[0], dx[1])) <= 1e-12 * std::max(1.0, l))
    return "your length is sqrt(dx^2 + dy^2): the z component of dx = x1 - x0 is missing "
           "(this spring's dz = " + fmt(dx[2]) + "); the length takes all three coordinates";
  return "l = sqrt(dx^T dx) with dx = x1 - x0 (a square root of the squared distance, not the "
         "squared distance)";
}
}  // namespace

WB_TEST(ParticleKineticEnergy, IsHalfVelocityTimesMassMatrixTimesVelocity, 2,
        "particle_kinetic_energy") {
  const double m = 2.3;
  EXPECT_TRUE(same_answer_twice("T of v = (0.3, 1.2, -3.1), m = 2.3, called twice",
                                wb::particle_kinetic_energy({0.3, 1.2, -3.1}, m),
                                wb::particle_kinetic_energy({0.3, 1.2, -3.1}, m)));
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(1.0, 0.0, 0.0), Eigen::Vector3d(0.0, -2.0, 0.5),
                                  Eigen::Vector3d(0.3, 1.2, -3.1), Eigen::Vector3d::Zero().eval()}) {
    const double expected = 0.5 * m * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    EXPECT_TRUE(near_rel("T for v = (" + fmt(v[0]) + ", " + fmt(v[1]) + ", " + fmt(v[2]) +
                             "), m = 2.3",
                         expected, wb::particle_kinetic_energy(v, m), 1e-14, 1e-12,
                         "T = 1/2 v^T (m I) v = 1/2 m (vx^2 + vy^2 + vz^2): every component "
                         "counts, and the factor 1/2"));
  }
}

WB_TEST(ParticleKineticEnergy, DependsOnSpeedAndMassOnly, 1, "particle_kinetic_energy") {
  const Eigen::Vector3d v(0.4, -1.1, 2.0);
  const Eigen::Vector3d turned = wb::test::some_rotation() * v;
  EXPECT_TRUE(agree_rel("T of a rotated velocity (same speed), m = 0.6",
                       wb::particle_kinetic_energy(v, 0.6),
                       wb::particle_kinetic_energy(turned, 0.6), 1e-13, 1e-12,
                       "T depends on |v| only: sum the squares of all three components"));
  EXPECT_TRUE(agree_rel("T with m = 3 against 5 times T with m = 0.6",
                       5 * wb::particle_kinetic_energy(v, 0.6), wb::particle_kinetic_energy(v, 3.0),
                       1e-13, 1e-12, "T is proportional to the mass m"));
}

WB_TEST(SpringLength, IsTheEuclideanDistanceBetweenTheEndPoints, 2, "spring_length") {
  EXPECT_TRUE(same_answer_twice("l from (0.3, -0.2, 1.1) to (1.4, 0.9, -0.6), called twice",
                                wb::spring_length({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6}),
                                wb::spring_length({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6})));
  for (const auto& c : wb::test::spring_cases()) {
    const Eigen::Vector3d d = c.x1 - c.x0;
    const double l = wb::spring_length(c.x0, c.x1);
    EXPECT_TRUE(near_rel("l for the spring " + c.name,
                         std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), l, 1e-14, 1e-12,
                         length_hint(d, l)));
  }
  EXPECT_TRUE(near_rel("l from (1, 2, 2) to (4, 6, 14)", 13.0,
                       wb::spring_length({1.0, 2.0, 2.0}, {4.0, 6.0, 14.0}), 1e-14, 1e-12,
                       length_hint({3.0, 4.0, 12.0},
                                   wb::spring_length({1.0, 2.0, 2.0}, {4.0, 6.0, 14.0}))));
}

WB_TEST(SpringLength, IsUnchangedByARigidMotionAndBySwappingTheEnds, 1, "spring_length") {
  const Eigen::Matrix3d R = wb::test::some_rotation();
  const Eigen::Vector3d t = wb::test::some_translation();
  for (const auto& c : wb::test::spring_cases()) {
    const double l = wb::spring_length(c.x0, c.x1);
    EXPECT_TRUE(agree_rel("l after rotating and translating the spring " + c.name, l,
                         wb::spring_length(R * c.x0 + t, R * c.x1 + t), 1e-13, 1e-12,
                         "a length depends on x1 - x0 only"));
    EXPECT_TRUE(agree_rel("l with the ends swapped, spring " + c.name, l,
                         wb::spring_length(c.x1, c.x0), 1e-14, 1e-12));
  }
}

WB_TEST(SpringPotentialEnergy, IsHalfKTimesTheStrainSquared, 2, "spring_potential_energy") {
  EXPECT_TRUE(same_answer_twice(
      "V from (0.3, -0.2, 1.1) to (1.4, 0.9, -0.6), l0 = 0.8, k = 40, called twice",
      wb::spring_potential_energy({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6}, 0.8, 40.0),
      wb::spring_potential_energy({0.3, -0.2, 1.1}, {1.4, 0.9, -0.6}, 0.8, 40.0)));
  for (const auto& c : wb::test::spring_cases())
    EXPECT_TRUE(near_rel("V for the spring " + c.name,
                         wb::test::spring_energy_in_test(wb::test::stack(c.x0, c.x1), c.l0, c.k),
                         wb::spring_potential_energy(c.x0, c.x1, c.l0, c.k), 1e-13, 1e-12,
                         "V = k/2 (l - l0)^2 with l = |x1 - x0|: the strain l - l0 is squared, "
                         "not l^2 - l0^2"));
}

WB_TEST(SpringPotentialEnergy, IsZeroOnlyAtTheRestLength, 1, "spring_potential_energy") {
  const double l0 = 1.7, k = 9.0;
  const Eigen::Vector3d x0(0.5, 0.5, 0.5), u = Eigen::Vector3d(2.0, -1.0, 2.0) / 3.0;
  EXPECT_TRUE(near_rel("V at the rest length l = l0 = 1.7", 0.0,
                       wb::spring_potential_energy(x0, x0 + l0 * u, l0, k), 1e-13, 1e-12,
                       "a spring at its rest length stores no energy: use l - l0, not l"));
  const double stretched = wb::spring_potential_energy(x0, x0 + (l0 + 0.4) * u, l0, k);
  const double compressed = wb::spring_potential_energy(x0, x0 + (l0 - 0.4) * u, l0, k);
  EXPECT_TRUE(near_rel("V stretched by 0.4 (l0 = 1.7, k = 9)", 0.5 * k * 0.16, stretched, 1e-12));
  EXPECT_TRUE(agree_rel("V compressed by 0.4 against V stretched by 0.4", stretched, compressed,
                       1e-12, 1e-12,
                       "(l - l0)^2 is the same for l0 + s and l0 - s: the rest length is the "
                       "minimum, which (l - l0) alone would not be"));
}

WB_TEST(SpringPotentialEnergy, IsUnchangedByARigidMotion, 1, "spring_potential_energy") {
  const Eigen::Matrix3d R = wb::test::some_rotation();
  const Eigen::Vector3d t = wb::test::some_translation();
  for (const auto& c : wb::test::spring_cases())
    EXPECT_TRUE(agree_rel("V after rotating and translating the spring " + c.name,
                         wb::spring_potential_energy(c.x0, c.x1, c.l0, c.k),
                         wb::spring_potential_energy(R * c.x0 + t, R * c.x1 + t, c.l0, c.k), 1e-12,
                         1e-12, "V may depend on the length |x1 - x0| only"));
}

WB_TEST(GravityPotentialEnergy, IsMinusMassTimesGDotX, 2, "gravity_potential_energy") {
  const double m = 0.35;
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  EXPECT_TRUE(same_answer_twice("V_g at x = (0.4, -3, 2), m = 0.35, called twice",
                                wb::gravity_potential_energy({0.4, -3.0, 2.0}, m, g),
                                wb::gravity_potential_energy({0.4, -3.0, 2.0}, m, g)));
  EXPECT_TRUE(near_rel("V_g at height z = 2 (m = 0.35, g = (0, 0, -9.81))", m * 9.81 * 2.0,
                       wb::gravity_potential_energy({0.4, -3.0, 2.0}, m, g), 1e-13, 1e-12,
                       "V_g = -m g^T x = m |g| z: it grows with height, so mind the sign"));
  // Below the origin's level (g . x > 0) V_g is negative: it is linear in x, not a magnitude.
  const char* below_hint =
      "V_g = -m g^T x is linear in x, so it is negative where g . x > 0 (below the origin's "
      "level) and keeps falling the further the particle goes along g: m |g . x| is a mistake "
      "that only points with g . x < 0 hide";
  EXPECT_TRUE(near_rel("V_g at depth z = -1.5, below the origin (g . x > 0; m = 0.35, "
                       "g = (0, 0, -9.81))",
                       -m * 9.81 * 1.5, wb::gravity_potential_energy({0.4, -3.0, -1.5}, m, g),
                       1e-13, 1e-12, below_hint));
  const Eigen::Vector3d tilted(1.5, -2.0, -6.0);
  const Eigen::Vector3d x(0.7, 1.3, -0.2);
  EXPECT_TRUE(near_rel("V_g with a tilted g = (1.5, -2, -6), m = 0.35",
                       -m * (1.5 * 0.7 - 2.0 * 1.3 + 6.0 * 0.2),
                       wb::gravity_potential_energy(x, m, tilted), 1e-13, 1e-12,
                       "use the whole vector g, not its z component only"));
  EXPECT_TRUE(near_rel("V_g at x = (2, -1, -0.5) with the tilted g = (1.5, -2, -6), where "
                       "g . x = 8 > 0 (m = 0.35)",
                       -m * (1.5 * 2.0 + 2.0 * 1.0 + 6.0 * 0.5),
                       wb::gravity_potential_energy({2.0, -1.0, -0.5}, m, tilted), 1e-13, 1e-12,
                       below_hint));
}

WB_TEST(GravityPotentialEnergy, LosesTheWorkThatGravityDoes, 1, "gravity_potential_energy") {
  const double m = 1.8;
  const Eigen::Vector3d g(0.5, -9.0, 0.0);
  const Eigen::Vector3d a(1.0, 4.0, -2.0), b(-0.5, 1.0, 3.0);
  // Gravity's force m g is constant: moving from a to b it does the work m g^T (b - a).
  EXPECT_TRUE(near_rel("V_g(a) - V_g(b) = work of m g from a to b (m = 1.8)",
                       m * g.dot(b - a),
                       wb::gravity_potential_energy(a, m, g) - wb::gravity_potential_energy(b, m, g),
                       1e-12, 1.0, "V_g = -m g^T x"));
  // From a (g . a = -35.5) across the level g . x = 0 to c (g . c = 14.5).
  const Eigen::Vector3d c(2.0, -1.5, 0.4);
  EXPECT_TRUE(near_rel("V_g(a) - V_g(c) = work of m g from a to c, across g . x = 0 (m = 1.8)",
                       m * g.dot(c - a),
                       wb::gravity_potential_energy(a, m, g) -
                           wb::gravity_potential_energy(c, m, g),
                       1e-12, 1.0,
                       "V_g = -m g^T x has no kink where g . x changes sign: gravity keeps "
                       "doing work m g^T (c - a) past that level, so no absolute value"));
}
