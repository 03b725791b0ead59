// Adaptive embedded Runge-Kutta pairs for a mass-spring scene, in Runge-Kutta-Nystrom form
// (library code, not an exercise). Chapter 4's explicit Runge-Kutta method with a Butcher
// tableau (A, b, c), given a second weight row bhat of lower order, estimates its own local
// error y - yhat for free; a controller then picks each step h so that this estimate stays at
// a tolerance. That is what GSL's rk8pd and Boost.Odeint's dopri5 do, and what the workbook's
// fixed-step methods (order <= 4) cannot match at tight tolerances (bench/work_precision).
//
// Nystrom form. On q'' = a(q) (no damping: the force ignores v), the stages of the first-order
// method applied to y = (q, v) have velocities V_i = v + h sum_j A_ij a_j, hence positions
//     Q_i = q + c_i h v + h^2 sum_j (A^2)_ij a_j,          a_i = a(Q_i),
//     q+  = q + h v + h^2 sum_i (b^T A)_i a_i,              v+  = v + h sum_i b_i a_i,
// with c = A 1. The same numbers as the first-order method (up to rounding), for half the
// arithmetic: the velocity stages are never formed and only accelerations are evaluated.
#pragma once

#include "wb/sim/simulator.h"

#include <Eigen/Core>

#include <string>

namespace wb::sim {

/// An explicit embedded pair: stages A (s x s, strictly lower), weights b of order p (the
/// solution kept) and bhat of order p_hat (the comparison); fsal when A's last row is b.
struct EmbeddedPair {
  std::string name;
  int order = 0;        ///< p, of b
  int order_hat = 0;    ///< p_hat < p, of bhat: the error estimate is O(h^(p_hat + 1))
  Eigen::MatrixXd A;
  Eigen::VectorXd b, bhat;
  bool fsal = false;    ///< first same as last: the last stage is a(q+), the next step's first
  int stages() const { return static_cast<int>(b.size()); }
};

/// Dormand and Prince's 5(4) pair, 7 stages, FSAL (6 evaluations a step): odeint's dopri5.
/// J. R. Dormand, P. J. Prince, J. Comput. Appl. Math. 6 (1980) 19-26.
EmbeddedPair dormand_prince_54();
/// Prince and Dormand's 8(7) pair, 13 stages (13 evaluations a step): GSL's rk8pd.
/// P. J. Prince, J. R. Dormand, J. Comput. Appl. Math. 7 (1981) 67-75.
EmbeddedPair prince_dormand_87();

struct AdaptiveStats {
  long accepted = 0, rejected = 0, evaluations = 0;
};

/// The scene's motion by an embedded pair under an error-per-step controller: a step is kept
/// when the RMS over the 6n coordinates of (y - yhat)_i / (tol (1 + max(|y_i|, |y+_i|))) is
/// <= 1, and the next h is h * 0.9 * err^(-1 / (p_hat + 1)), within [0.2, 5] (<= 1 after a
/// rejection). The first h follows Hairer, Norsett and Wanner (Solving ODEs I, II.4).
/// Pinned vertices have inverse mass 0 and never move, as in the Simulator.
class AdaptiveNystrom {
 public:
  /// Throws std::invalid_argument for a scene the Simulator refuses, a damped scene (the
  /// Nystrom form needs a force that does not depend on v), a pair that is not explicit, or
  /// tolerance <= 0.
  AdaptiveNystrom(const Scene& scene, EmbeddedPair pair, double tolerance);

  /// Sets the state (3n each, finite); pinned velocities are set to 0. Resets the step size.
  void set_state(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// Integrates over [t, t + T] (T > 0), landing on t + T exactly. A step whose stages are not
  /// finite is rejected like one with a large error, so the state stays finite. Throws
  /// std::runtime_error naming t and h when the step size underflows (a diverging or stiff
  /// scene) and after max_steps steps.
  void advance(double T, long max_steps = 10'000'000);
  /// One step of fixed size h > 0 without error control (for order tests).
  void step_fixed(double h);

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& v() const { return v_; }
  double time() const { return t_; }
  const AdaptiveStats& stats() const { return stats_; }
  const EmbeddedPair& pair() const { return pair_; }
  std::string name() const { return pair_.name; }

 private:
  Scene scene_;
  SpringSet springs_;  // the mesh's springs as arrays
  EmbeddedPair pair_;
  double tol_;
  Eigen::MatrixXd A2t_;                 // (A^2)^T: column i holds stage i's position weights
  Eigen::VectorXd c_, bA_, b_, eA_, e_; // c = A 1, b^T A, b, (b - bhat)^T A, b - bhat
  double e_sum_ = 0;                    // sum(b - bhat): the h v term of the position error
  Eigen::VectorXd w3_, g3_;             // per coordinate: inverse mass and g (0 at pins)
  bool linear_ = false;                 // every rest length 0: the forces need no square root
  Eigen::VectorXd q_, v_, qt_, q_new_, v_new_, eq_, ev_;  // eq_, ev_: the error estimate
  Eigen::MatrixXd a_;                   // 3n x s: the stage accelerations
  bool a1_valid_ = false;               // a_.col(0) = a(q_)
  double t_ = 0, h_ = 0;
  AdaptiveStats stats_;

  void accel(const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> a);
  double attempt(double h);  // stages and the candidate q_new_, v_new_; returns the error norm
  void accept();
  double initial_step(double T);
};

}  // namespace wb::sim
