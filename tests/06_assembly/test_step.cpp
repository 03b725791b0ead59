// Chapter 6, the linearly-implicit step (eq. 6.7, 6.8): it solves its linear system, converges
// at first order to a stiff GSL reference (msbdf with the analytic Jacobian), loses energy, and
// survives a stiff chain at dt = 1/30. M, K and f are built here with dense selection matrices
// (dense_assembly.h), so these tests grade the step alone.
#include "assembly.h"
#include "compare.h"
#include "dense_assembly.h"
#include "graded.h"
#include "same_answer.h"
#include "gsl_reference.h"

#include <cmath>
#include <vector>

using wb::test::bounded;
using wb::test::each_step;
using wb::test::fmt;
using wb::test::has_size;
using wb::test::matrices_agree;
using wb::test::matrices_near;
using wb::test::near_rel;
using wb::test::Order;
using wb::test::same_answer_twice;

namespace {

Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd& A) { return A.sparseView(); }

Eigen::MatrixXd dense_mass(const wb::Mesh& mesh) {
  Eigen::VectorXd d(3 * mesh.vertices());
  for (Eigen::Index i = 0; i < mesh.vertices(); ++i) d.segment<3>(3 * i).setConstant(mesh.m[i]);
  return d.asDiagonal();
}

// Steps the springs-only mesh with the student's step, K and f from the dense sums.
wb::MeshState run(const wb::Mesh& mesh, wb::MeshState s, double dt, int steps,
                  std::vector<double>* energies = nullptr) {
  const Eigen::SparseMatrix<double> M = sparse(dense_mass(mesh));
  for (int n = 0; n < steps; ++n) {
    const Eigen::SparseMatrix<double> K = sparse(wb::test::dense_stiffness(s.q, mesh));
    s = wb::linearly_implicit_step(s.q, s.v, M, K, wb::test::dense_forces(s.q, mesh), dt);
    if (s.q.size() != M.rows() || s.v.size() != M.rows() || !s.q.allFinite() || !s.v.allFinite())
      break;
    if (energies)
      energies->push_back(wb::test::kinetic_energy(s.v, mesh) + wb::test::spring_energy(s.q, mesh));
  }
  return s;
}

// y = (q, v): q' = v, v' = M^-1 f(q); Jacobian [[0, I], [M^-1 K, 0]].
wb::test::OdeSystem mesh_ode(const wb::Mesh& mesh) {
  const auto n3 = static_cast<Eigen::Index>(3 * mesh.vertices());
  Eigen::VectorXd inv_m(n3);
  for (Eigen::Index i = 0; i < mesh.vertices(); ++i)
    inv_m.segment<3>(3 * i).setConstant(1.0 / mesh.m[i]);
  wb::test::OdeSystem ode;
  ode.dim = static_cast<std::size_t>(2 * n3);
  ode.rhs = [=](double, const double* y, double* dy) {
    const Eigen::Map<const Eigen::VectorXd> q(y, n3), v(y + n3, n3);
    Eigen::Map<Eigen::VectorXd>(dy, n3) = v;
    Eigen::Map<Eigen::VectorXd>(dy + n3, n3) =
        inv_m.cwiseProduct(wb::test::dense_forces(q, mesh));
  };
  ode.jacobian = [=](double, const double* y, double* dfdy, double* dfdt) {
    const Eigen::Map<const Eigen::VectorXd> q(y, n3);
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    Eigen::Map<RowMajor> J(dfdy, 2 * n3, 2 * n3);
    J.setZero();
    J.topRightCorner(n3, n3).setIdentity();
    J.bottomLeftCorner(n3, n3) = inv_m.asDiagonal() * wb::test::dense_stiffness(q, mesh);
    Eigen::Map<Eigen::VectorXd>(dfdt, 2 * n3).setZero();
  };
  return ode;
}

}  // namespace

WB_TEST(LinearlyImplicitStep, SolvesItsLinearSystemAndMovesWithTheNewVelocity, 2,
        "linearly_implicit_step") {
  const wb::Mesh cloth = wb::test::small_cloth();
  const Eigen::VectorXd q = wb::test::perturbed(cloth, 0.06, 21);
  const Eigen::VectorXd v = wb::test::perturbed(cloth, 0.5, 22) - wb::flatten(cloth.X);
  Eigen::VectorXd f = wb::test::dense_forces(q, cloth);
  for (Eigen::Index i = 0; i < cloth.vertices(); ++i) f[3 * i + 2] -= 9.81 * cloth.m[i];
  const Eigen::MatrixXd M = dense_mass(cloth), K = wb::test::dense_stiffness(q, cloth);
  const double dt = 0.04;
  const wb::MeshState next = wb::linearly_implicit_step(q, v, sparse(M), sparse(K), f, dt);
  const wb::MeshState again = wb::linearly_implicit_step(q, v, sparse(M), sparse(K), f, dt);
  EXPECT_TRUE(same_answer_twice("v+ of the same step (4 x 3 cloth, dt = 0.04), taken twice",
                                next.v, again.v));
  EXPECT_TRUE(same_answer_twice("q+ of the same step, taken twice", next.q, again.q));
  ASSERT_EQ(next.v.size(), q.size());
  ASSERT_EQ(next.q.size(), q.size());
  EXPECT_TRUE(matrices_near("residual (M - dt^2 K) v+ - (M v + dt f), 4 x 3 cloth, dt = 0.04",
                            Eigen::VectorXd::Zero(q.size()),
                            (M - dt * dt * K) * next.v - (M * v + dt * f), 1e-10,
                            "solve (M - dt^2 K) v+ = M v + dt f: dt squared, and minus K"));
  EXPECT_TRUE(matrices_agree("q+ against q + dt v+", q + dt * next.v, next.q, 1e-12,
                            "the position moves with the NEW velocity v+ (that is what makes "
                            "the step implicit)"));
}

WB_TEST(LinearlyImplicitStep, ConvergesAtFirstOrderToAGslMsbdfReference, 3,
        "linearly_implicit_step") {
  const wb::Mesh chain = wb::test::test_chain(6, 25.0);
  const wb::MeshState start{wb::test::perturbed(chain, 0.06, 2),
                            wb::test::perturbed(chain, 0.3, 4) - wb::flatten(chain.X)};
  const double T = 0.5;
  Eigen::VectorXd y0(2 * start.q.size());
  y0 << start.q, start.v;
  const Eigen::VectorXd ref =
      wb::test::gsl_solve_at(mesh_ode(chain), y0, 0.0, T, wb::test::GslMethod::msbdf, 1e-11, 1e-11);
  std::vector<double> errors;
  for (int steps : {200, 400, 800}) {
    const wb::MeshState end = run(chain, start, T / steps, steps);
    ASSERT_EQ(end.q.size(), start.q.size());
    Eigen::VectorXd y(y0.size());
    y << end.q, end.v;
    errors.push_back((y - ref).norm() / ref.norm());
  }
  const std::string where = " (chain of 6, k = 25, masses 0.15..0.35, t = 0.5)";
  EXPECT_TRUE(bounded("relative error of (q, v) at dt = 0.5/800" + where, errors.back(),
                      Order::below, 1e-2, 0.0, "the step is far from M qddot = f(q)"));
  for (std::size_t i = 0; i + 1 < errors.size(); ++i)
    EXPECT_TRUE(near_rel("error ratio when halving dt" + where, 2.0, errors[i] / errors[i + 1],
                         0.25, 1.0,
                         "a first-order method halves its error with dt; errors: " +
                             fmt(errors[0]) + ", " + fmt(errors[1]) + ", " + fmt(errors[2])));
}

WB_TEST(LinearlyImplicitStep, LosesEnergyEveryStep, 1, "linearly_implicit_step") {
  const wb::Mesh cloth = wb::test::small_cloth();
  const wb::MeshState start{wb::test::perturbed(cloth, 0.05, 9),
                            Eigen::VectorXd::Zero(3 * cloth.vertices())};
  std::vector<double> E{wb::test::spring_energy(start.q, cloth)};
  run(cloth, start, 0.02, 150, &E);
  ASSERT_TRUE(has_size("count of energies: the start and 150 steps that kept the state finite "
                       "and of size 3n (4 x 3 cloth, dt = 0.02)",
                       151, static_cast<Eigen::Index>(E.size()),
                       "the state became non-finite or changed size"));
  ASSERT_TRUE(each_step("energy T + V at every step (4 x 3 cloth, dt = 0.02), which must not "
                        "grow: backward Euler damps, it never adds energy",
                        E, Order::at_most, 1e-9, "is the matrix M - dt^2 K (not M + dt^2 K)?"));
  EXPECT_TRUE(bounded("energy after 150 steps (4 x 3 cloth, dt = 0.02), which should have "
                      "dropped below half the energy at the start",
                      E.back(), Order::below, 0.5 * E.front()));
}

WB_TEST(LinearlyImplicitStep, StaysBoundedOnAStiffChainAtDtOneThirtieth, 1,
        "linearly_implicit_step") {
  const wb::Mesh chain = wb::test::test_chain(8, 1e6);  // w dt ~ 100 for dt = 1/30
  const wb::MeshState start{wb::test::perturbed(chain, 0.03, 5),
                            Eigen::VectorXd::Zero(3 * chain.vertices())};
  const double E0 = wb::test::spring_energy(start.q, chain);
  std::vector<double> E;
  const wb::MeshState end = run(chain, start, 1.0 / 30, 300, &E);
  ASSERT_TRUE(has_size("count of steps that kept the state finite and of size 3n (stiff chain "
                       "of 8, k = 1e6, dt = 1/30)",
                       300, static_cast<Eigen::Index>(E.size()), "the state became non-finite"));
  EXPECT_TRUE(bounded("energy after 300 steps on a stiff chain (k = 1e6, dt = 1/30), which must "
                      "not exceed the energy at the start: the step must stay stable",
                      E.back(), Order::at_most, E0));
  EXPECT_TRUE(bounded("largest |q - q0| after 300 steps on a stiff chain (k = 1e6, dt = 1/30)",
                      (end.q - start.q).cwiseAbs().maxCoeff(), Order::below, 1.0, 0.0,
                      "the chain flew apart"));
}
