// The benchmarks' first-order systems (bench/problems.h), on which GSL and Boost.Odeint run:
// the Jacobian that msbdf, bsimp and rosenbrock4 use against central finite differences, and
// the slope against the Simulator's own acceleration.
#include "problems.h"

#include <gtest/gtest.h>

#include <cmath>

namespace {

TEST(BenchProblems, MeshJacobianMatchesFiniteDifferences) {
  const wb::sim::Setup scene(wb::chain(7, 0.1, 40.0, 0.03), Eigen::VectorXi::Constant(1, 0),
                                 Eigen::Vector3d(0, 0, -9.81), 0.01, wb::Integrator::rk4);
  const wb::bench::MeshProblem p(scene);
  const std::size_t d = p.dim();
  Eigen::VectorXd y(static_cast<Eigen::Index>(d));
  for (std::size_t i = 0; i < d; ++i) y[static_cast<Eigen::Index>(i)] = 0.1 * std::sin(1.3 * static_cast<double>(i));
  y.head(21) += wb::flatten(scene.mesh.X);
  std::vector<double> J(d * d);
  p.jacobian(y.data(), J.data());
  Eigen::VectorXd fp(static_cast<Eigen::Index>(d)), fm(static_cast<Eigen::Index>(d));
  double worst = 0, scale = 0;
  for (std::size_t c = 0; c < d; ++c) {
    Eigen::VectorXd yp = y, ym = y;
    yp[static_cast<Eigen::Index>(c)] += 1e-6, ym[static_cast<Eigen::Index>(c)] -= 1e-6;
    p.deriv(yp.data(), fp.data());
    p.deriv(ym.data(), fm.data());
    for (std::size_t r = 0; r < d; ++r) {
      const double fd = (fp[static_cast<Eigen::Index>(r)] - fm[static_cast<Eigen::Index>(r)]) / 2e-6;
      worst = std::max(worst, std::abs(fd - J[r * d + c]));
      scale = std::max(scale, std::abs(J[r * d + c]));
    }
  }
  EXPECT_LT(worst, 1e-6 * scale) << "dF/dy against central differences";
}

TEST(BenchProblems, MeshSlopeIsTheSimulatorsAcceleration) {
  // one forward Euler step of the Simulator is y + h F(y)
  wb::sim::Setup scene(wb::grid_cloth(4, 3, 0.6, 0.4, {70.0, 9.0, 0.0}, 0.2), wb::top_corners(4, 3),
                           Eigen::Vector3d(0, 0, -9.81), 1e-3, wb::Integrator::forward_euler);
  const wb::bench::MeshProblem p(scene);
  wb::sim::Simulator s(scene);
  Eigen::VectorXd y(static_cast<Eigen::Index>(p.dim())), F(y.size());
  y << s.q(), s.v();
  p.deriv(y.data(), F.data());
  s.step();
  Eigen::VectorXd next(y.size());
  next << s.q(), s.v();
  EXPECT_LT((next - (y + 1e-3 * F)).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
