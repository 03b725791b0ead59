// Chapter 7, the reduced step (eq. 7.4, 7.5): it equals the full system with the pinned rows and
// columns removed, its pinned vertices never move, and a cloth pinned at two corners comes to
// rest where the free coordinates feel no force. P is built in the test, M, K and f with chapter
// 6's reference assembly, so these tests grade reduced_step alone.
#include "assembly.h"
#include "compare.h"
#include "graded.h"
#include "pins.h"
#include "pins_in_test.h"
#include "same_answer.h"
#include "wb/scene.h"

#include <Eigen/Dense>

#include <random>
#include <vector>

using wb::test::bounded;
using wb::test::fmt;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::Order;
using wb::test::same_answer_twice;

namespace {

const Eigen::Vector3d g(0.0, 0.0, -9.81);

// The total force and the stiffness at q: springs (chapter 6's reference) and gravity.
struct Linearised {
  Eigen::VectorXd f;
  Eigen::SparseMatrix<double> K;
};
Linearised linearise(const wb::Mesh& mesh, const Eigen::VectorXd& q) {
  return {wb::assemble_forces(q, mesh.E, mesh.l0, mesh.k) + wb::test::gravity_in_test(mesh, g),
          wb::assemble_stiffness(q, mesh.E, mesh.l0, mesh.k)};
}

wb::Mesh hanging_cloth(int nx, int ny) {
  return wb::grid_cloth(nx, ny, 1.0, 1.0, {400.0, 100.0, 20.0}, 0.5);
}

}  // namespace

WB_TEST(ReducedStep, EqualsTheFullSystemWithPinnedRowsAndColumnsRemoved, 3, "reduced_step") {
  const int nx = 4, ny = 3, n = nx * ny;
  const wb::Mesh cloth = hanging_cloth(nx, ny);
  const Eigen::VectorXi pinned = wb::top_corners(nx, ny);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q = wb::flatten(cloth.X), v(3 * n);
  for (int i = 0; i < 3 * n; ++i) q[i] += 0.05 * u(rng), v[i] = u(rng);
  for (int c : wb::test::coordinates(n, pinned, false)) v[c] = 0;  // pinned vertices are at rest
  const auto [f, K] = linearise(cloth, q);
  const Eigen::SparseMatrix<double> M = wb::mass_matrix(cloth.m);
  const double dt = 0.05;

  // The full system, then the free rows and columns only, solved densely.
  const Eigen::MatrixXd A = Eigen::MatrixXd(M) - dt * dt * Eigen::MatrixXd(K);
  const Eigen::VectorXd rhs = M * v + dt * f;
  const std::vector<int> free = wb::test::coordinates(n, pinned, true);
  const auto nf = static_cast<Eigen::Index>(free.size());
  Eigen::MatrixXd A_free(nf, nf);
  Eigen::VectorXd rhs_free(nf);
  for (Eigen::Index r = 0; r < nf; ++r) {
    rhs_free[r] = rhs[free[r]];
    for (Eigen::Index c = 0; c < nf; ++c) A_free(r, c) = A(free[r], free[c]);
  }
  const Eigen::VectorXd v_free = A_free.fullPivLu().solve(rhs_free);
  Eigen::VectorXd v_next = Eigen::VectorXd::Zero(3 * n);
  for (Eigen::Index r = 0; r < nf; ++r) v_next[free[r]] = v_free[r];

  const wb::MeshState next =
      wb::reduced_step(q, v, M, K, f, wb::test::selection_in_test(n, pinned), dt);
  const wb::MeshState again =
      wb::reduced_step(q, v, M, K, f, wb::test::selection_in_test(n, pinned), dt);
  EXPECT_TRUE(same_answer_twice("v+ of the same reduced step (4 x 3 cloth), taken twice", next.v,
                                again.v));
  EXPECT_TRUE(same_answer_twice("q+ of the same reduced step, taken twice", next.q, again.q));
  ASSERT_EQ(next.v.size(), 3 * n) << "reduced_step returns the FULL state (3n-vectors)";
  ASSERT_EQ(next.q.size(), 3 * n) << "reduced_step returns the FULL state (3n-vectors)";
  EXPECT_TRUE(matrices_near("v+ against the full system with pinned rows and columns removed "
                            "(4 x 3 cloth, corners pinned, dt = 0.05)",
                            v_next, next.v, 1e-10,
                            "solve P (M - dt^2 K) P^T v^ = P M v + dt P f, then v+ = P^T v^ "
                            "(zero at the pins)"));
  EXPECT_TRUE(matrices_agree("q+ against q + dt v+", q + dt * v_next, next.q, 1e-10,
                            "q+ = q + dt P^T v^+, with the new velocity"));
}

WB_TEST(ReducedStep, NeverMovesThePinnedVerticesOver1000Steps, 2, "reduced_step") {
  const int nx = 6, ny = 5, n = nx * ny;
  const wb::Mesh cloth = hanging_cloth(nx, ny);
  Eigen::VectorXi pinned(3);
  pinned << wb::top_corners(nx, ny), 2;  // two top corners and a bottom vertex
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(n, pinned);
  const Eigen::SparseMatrix<double> M = wb::mass_matrix(cloth.m);
  wb::MeshState s{wb::flatten(cloth.X), Eigen::VectorXd::Zero(3 * n)};
  const Eigen::VectorXd q0 = s.q;
  for (int step = 1; step <= 1000; ++step) {
    const auto [f, K] = linearise(cloth, s.q);
    s = wb::reduced_step(s.q, s.v, M, K, f, P, 1.0 / 60);
    ASSERT_EQ(s.q.size(), 3 * n);
    ASSERT_TRUE(s.q.allFinite()) << "non-finite positions at step " << step;
    for (Eigen::Index p = 0; p < pinned.size(); ++p)
      ASSERT_TRUE(matrices_near("pinned vertex " + std::to_string(pinned[p]) + " at step " +
                                    std::to_string(step) + " (6 x 5 cloth, dt = 1/60)",
                                q0.segment<3>(3 * pinned[p]), s.q.segment<3>(3 * pinned[p]),
                                1e-12,
                                "only the free coordinates may enter the solve: v+ = P^T v^ is "
                                "zero at the pins"));
  }
  EXPECT_LT(s.q.maxCoeff(), 1.5) << "the cloth flew off";
  EXPECT_LT(s.q[3 * 5 + 2], -0.2) << "the free bottom corner (vertex 5) should hang below the pins";
}

WB_TEST(ReducedStep, BringsAClothPinnedAtTwoCornersToAStaticEquilibrium, 3, "reduced_step") {
  const int nx = 7, ny = 7, n = nx * ny;
  const wb::Mesh cloth = hanging_cloth(nx, ny);
  const Eigen::VectorXi pinned = wb::top_corners(nx, ny);
  const Eigen::SparseMatrix<double> P = wb::test::selection_in_test(n, pinned);
  const Eigen::SparseMatrix<double> M = wb::mass_matrix(cloth.m);
  const double weight = (P * wb::test::gravity_in_test(cloth, g)).norm();
  wb::MeshState s{wb::flatten(cloth.X), Eigen::VectorXd::Zero(3 * n)};
  const int steps = 400;
  int step = 1;   // the steps stop at the first whose q has the wrong size or is not finite
  for (; step <= steps; ++step) {
    const auto [f, K] = linearise(cloth, s.q);
    s = wb::reduced_step(s.q, s.v, M, K, f, P, 0.1);
    if (s.q.size() != 3 * n || !s.q.allFinite()) break;
  }
  const std::string where = " (7 x 7 cloth pinned at its two top corners, dt = 0.1)";
  ASSERT_TRUE(wb::test::has_size("size of q after every step" + where, 3 * n, s.q.size(),
                                 "reduced_step returns the FULL state (3n-vectors)"))
      << "  (at step " << step << ")";
  ASSERT_TRUE(wb::test::all_finite("positions q after every step" + where, s.q))
      << "  (non-finite positions at step " << step << ")";
  const double residual = (P * linearise(cloth, s.q).f).norm();
  EXPECT_TRUE(bounded("force on the free coordinates |P f| after " + std::to_string(steps) +
                          " steps, against 1e-6 times the cloth's free weight" + where,
                      residual, Order::below, 1e-6 * weight, 0.0, "the cloth is not at rest"));
  EXPECT_TRUE(bounded("|v^| = |P v| after " + std::to_string(steps) + " steps" + where,
                      (P * s.v).norm(), Order::below, 1e-6, 0.0, "the cloth still moves"));
  EXPECT_TRUE(bounded("height z of the middle of the bottom edge (vertex 3) after " +
                          std::to_string(steps) + " steps" + where,
                      s.q.segment<3>(3 * 3)[2], Order::below, -0.5, 0.0,
                      "it should hang about a metre below the pins"));
}
