// The fast simulator's explicit steps (chapters 3-4): the acceleration and forward Euler,
// symplectic Euler, Heun and RK4 (RK4 without damping and stiffness: rk4_nystrom.cpp).
#include "fast_kernels.h"
#include "implicit_systems.h"

namespace wb::sim {

// ---------------------------------------------------------------------------------------------
// The acceleration a = M^-1 f(q, v)
// ---------------------------------------------------------------------------------------------

// a = M^-1 f(q, v) at the free coordinates, 0 at the pinned ones (their inverse mass is 0).
void FastKernels::accel(const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                        const Eigen::VectorXd& v, Eigen::VectorXd& a) {
  if (gravity_term_)
    a = mg3_;  // the force of gravity, m g, to which the springs' forces add
  else
    a.setZero();
  if (stiffness_) {  // Skips::stiffness off: assemble K too, as code that always builds f and K does
    stiffness_->assemble(springs_, setup_.hessian, setup_.dt * setup_.dt, q.data(), a.data());
  } else if (linear_) {
    add_linear_spring_forces(springs_, q.data(), a.data());
  } else {
    add_spring_forces(springs_, q.data(), a.data());
  }
  add_anchor_forces(anchors, q, a);
  a = a.cwiseProduct(w3_);  // 0 at the pinned coordinates (anchored or not)
  if (damping_term_) a -= setup_.damping * v;
}

// ---------------------------------------------------------------------------------------------
// One explicit step
// ---------------------------------------------------------------------------------------------

void FastKernels::whole_step(const std::vector<Anchor>& anchors, Eigen::VectorXd& q,
                             Eigen::VectorXd& v) {
  const double h = setup_.dt;
  switch (setup_.integrator) {
    case Integrator::forward_euler:  // (eq. 3.4)
      accel(anchors, q, v, a1_);
      q += h * v;
      v += h * a1_;
      break;
    case Integrator::symplectic_euler:  // (eq. 3.11)
      accel(anchors, q, v, a1_);
      v += h * a1_;
      q += h * v;
      break;
    case Integrator::heun:  // (eq. 4.2)
      accel(anchors, q, v, a1_);
      qt_ = q + h * v;
      if (damping_term_) {
        vt_ = v + h * a1_;
        accel(anchors, qt_, vt_, a2_);
        q += (h / 2) * (v + vt_);
      } else {  // the force ignores v: the velocity stage v + h a1 is only needed in q+
        accel(anchors, qt_, v, a2_);
        q += h * v + (h * h / 2) * a1_;
      }
      v += (h / 2) * (a1_ + a2_);
      break;
    case Integrator::rk4:  // (eq. 4.3)
      if (damping_term_) {
        accel(anchors, q, v, a1_);
        qt_ = q + (h / 2) * v;
        vt_ = v + (h / 2) * a1_;                         // v2
        f_ = v + 2 * vt_;                               // the sum of the q-slopes so far
        accel(anchors, qt_, vt_, a2_);
        qt_ = q + (h / 2) * vt_;
        vt_ = v + (h / 2) * a2_;                         // v3
        f_ += 2 * vt_;
        accel(anchors, qt_, vt_, a3_);
        qt_ = q + h * vt_;
        vt_ = v + h * a3_;                               // v4
        f_ += vt_;
        accel(anchors, qt_, vt_, a4_);
        q += (h / 6) * f_;
      } else {
        // Runge-Kutta-Nystrom form: with a force independent of v, the stage velocities are
        // v + c h a_i, so the stage positions follow from q, v and the a_i directly. Without
        // the stiffness (Skips::stiffness on) and anchors this is rk4_nystrom_step, fused into
        // 4 passes.
        if (!stiffness_ && anchors.empty()) return rk4_nystrom_step(q, v);
        accel(anchors, q, v, a1_);
        qt_ = q + (h / 2) * v;
        accel(anchors, qt_, v, a2_);
        qt_ = q + (h / 2) * v + (h * h / 4) * a1_;
        accel(anchors, qt_, v, a3_);
        qt_ = q + h * v + (h * h / 2) * a2_;
        accel(anchors, qt_, v, a4_);
        q += h * v + (h * h / 6) * (a1_ + a2_ + a3_);
      }
      v += (h / 6) * (a1_ + 2 * a2_ + 2 * a3_ + a4_);
      break;
    case Integrator::linearly_implicit:  // the driver's three stages
    case Integrator::backward_euler:     // refused by the constructor
      break;
  }
}

}  // namespace wb::sim
