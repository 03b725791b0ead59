// Random dynamics for the equivalence programs of chapters 3 and 4 (see equivalence.h): n = 1
// to 4 degrees of freedom of different masses, each a damped spring with a cubic term, joined
// to its neighbour by a coupling spring, so that K = df/dq is neither diagonal nor constant:
//   f = -k.q - c.q^3 - b.v - kappa L q,   K = -diag(k + 3 c.q^2) - kappa L,
// L the path graph's Laplacian; states of both signs; steps from 0.001 to 0.2.
#pragma once

#include "equivalence.h"
#include "integrator.h"

namespace wb::equivalence {

struct Problem {
  Dynamics d;
  State y;
  double dt;
  std::string text;
};

inline MatrixXd path_laplacian(Eigen::Index n) {
  MatrixXd L = MatrixXd::Zero(n, n);
  for (Eigen::Index i = 0; i + 1 < n; ++i) {
    L(i, i) += 1;
    L(i + 1, i + 1) += 1;
    L(i, i + 1) -= 1;
    L(i + 1, i) -= 1;
  }
  return L;
}

inline Problem problem(Draw& draw) {
  const Eigen::Index n = draw.integer(1, 4);
  const VectorXd m = draw.vector(n, 0.2, 5), k = draw.vector(n, 0.5, 20);
  const VectorXd c = draw.vector(n, 0, 2), b = draw.vector(n, 0, 0.5);
  const double kappa = n > 1 ? draw.uniform(0, 5) : 0.0;
  const MatrixXd L = path_laplacian(n);
  Dynamics d(
      m,
      [=](const VectorXd& q, const VectorXd& v, VectorXd& f) {
        f = -k.cwiseProduct(q) - c.cwiseProduct(q.cwiseAbs2().cwiseProduct(q)) - b.cwiseProduct(v) -
            kappa * L * q;
      },
      [=](const VectorXd& q, MatrixXd& K) {
        K = -(k + 3 * c.cwiseProduct(q.cwiseAbs2())).asDiagonal().toDenseMatrix() - kappa * L;
      },
      [=](const VectorXd& q) {
        return 0.5 * k.dot(q.cwiseAbs2()) + 0.25 * c.dot(q.cwiseAbs2().cwiseAbs2()) +
               0.5 * kappa * q.dot(L * q);
      });
  State y(draw.vector(n, -2, 2), draw.vector(n, -2, 2));
  const double dt = draw.uniform(0.001, 0.2);
  const std::string t = "n = " + std::to_string(n) + ", m = " + text(m) + ", k = " + text(k) +
                        ", c = " + text(c) + ", b = " + text(b) + ", kappa = " +
                        std::to_string(kappa) + ", q = " + text(y.q) + ", v = " + text(y.v) +
                        ", dt = " + std::to_string(dt);
  return {std::move(d), std::move(y), dt, t};
}

/// A case for a step of the shape of wb::Step: one step from a random state, fresh scratch.
template <typename Step>
Case step_case(Step step) {
  return [step](Draw& draw, std::ostream& in, Numbers& out) {
    Problem p = problem(draw);
    in << p.text;
    Workspace w(p.d.size(), 4);
    step(p.d, p.dt, p.y, w);
    out << p.y.q << p.y.v;
  };
}

}  // namespace wb::equivalence
