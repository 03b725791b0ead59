// The fast kernels' linearly-implicit step (chapters 6-7), as the driver's three stages
// (wb/step_driver.h): assemble, factorise, solve. Around them: Solver::automatic's trial (the
// policy of solver_trial.h), the generic path (Skips::pattern off), assembly through the
// indices found once, LDL^T or CG, and CG's fall-back to LDL^T (solve asks the driver for the
// step again).
#include "fast_kernels.h"
#include "implicit_systems.h"

#include "wb/step_check.h"

#include "assembly.h"  // the textbook kernels of the generic path: chapters 6 and 7
#include "pins.h"
#include "simulate.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace wb::sim {

using namespace detail;

// ---------------------------------------------------------------------------------------------
// Solver::automatic's trial, and the phases' times
// ---------------------------------------------------------------------------------------------

void FastKernels::phase(double& total) {
  if (!setup_.time_phases) return;
  const Clock::time_point now = Clock::now();
  total += std::chrono::duration<double>(now - phase_start_).count();
  phase_start_ = now;
}

void FastKernels::follow_trial() {
  solver_ = imp_->trial.candidate() == SolverTrial::Candidate::ldlt ? Solver::ldlt : Solver::cg;
}

// The trial (solver_trial.h): the candidate of this step, its clock started.
void FastKernels::choose_solver(const Eigen::VectorXd& q) {
  Implicit& s = *imp_;
  if (!s.trial.running()) return;
  s.trial.start_step();
  follow_trial();
  if (s.trial.at_first_step() && s.cg_built && !s.constant) {
    // The multigrid hierarchy (its aggregates follow the coupling strengths it first sees,
    // and are kept) built from the first step's matrix, as for a scene that names it, rather
    // than at the trial's seventh step. (f_ is zeroed by assemble: the forces written here go.)
    s.cgs.assemble(springs_, setup_.hessian, setup_.dt * setup_.dt, q.data(), f_.data());
    s.cg.prepare(s.cgs.B);
    s.cg_other.prepare(s.cgs.B);
  }
}

// After the solve: the energy safeguard, and the trial step's time (after the last, the trial
// keeps the fastest solver).
void FastKernels::finish_step(Eigen::VectorXd& q, Eigen::VectorXd& v) {
  if (setup_.max_newton_iterations > 1) newton_safeguard(q, v);
  if (!imp_->trial.running()) return;
  imp_->trial.finish_step();
  follow_trial();
}

// ---------------------------------------------------------------------------------------------
// Stage 1: assemble f and the values of A
// ---------------------------------------------------------------------------------------------

void FastKernels::assemble(long step, const std::vector<Anchor>& anchors, const Eigen::VectorXd& q,
                           const Eigen::VectorXd& v) {
  Implicit& s = *imp_;
  steps_ = step - 1;
  const double dt = setup_.dt, dt2 = dt * dt;
  if (setup_.time_phases) phase_start_ = Clock::now();
  choose_solver(q);
  if (setup_.max_newton_iterations > 1) energy_before_ = energy(q, v).total(), q_old_ = q, v_old_ = v;
  // A linear scene's A, factorised once, holds while no anchor changes it: an anchored step,
  // and the first step after the last one, assemble and factorise A as any scene does.
  constant_ = s.constant && anchors.empty() && !s.constant_stale;
  s.constant_stale = s.constant && !anchors.empty();
  // The anchors: their forces into f_, and their dt^2 k I into the diagonal block of each free
  // anchored vertex (its slot p in the unknowns u), written by add(p, dt^2 k).
  const auto add_anchors = [&](const Unknowns& u, auto&& add) {
    add_anchor_forces(anchors, q, f_);
    for (const Anchor& a : anchors) {
      const int p = u.slot_of_vertex[static_cast<std::size_t>(a.vertex)];
      if (p >= 0) add(p, dt2 * a.k);
    }
  };

  f_.setZero();
  if (s.generic && solver_ == Solver::ldlt) {
    // Skips::pattern off, LDL^T: what most course code does, and the chapters' own functions
    // do: chapter 6's assembly (eq. 6.4, 6.5: triplets, setFromTriplets), the anchors, and
    // P (M_step - dt^2 K) P^T with chapter 7's P.
    const Mesh& mesh = setup_.mesh;
    Eigen::SparseMatrix<double> K = scene_stiffness(setup_, q);
    f_ = assemble_forces(q, mesh.E, mesh.l0, mesh.k);  // (gravity: below, as on every path)
    add_anchor_forces(anchors, q, f_);
    add_anchor_stiffness(anchors, K);
    s.generic_A = s.generic_P * (s.generic_M - dt2 * K) * s.generic_P.transpose();
  } else if (s.generic) {  // CG: its block pattern rebuilt (sorting every row) first
    s.cgs.B = BlockCsr(springs_, s.cgs.u);
    s.cgs.assemble(springs_, setup_.hessian, dt2, q.data(), f_.data());
    add_anchors(s.cgs.u, [&](int p, double c) { s.cgs.add_diagonal(p, c); });
  } else if (constant_) {  // f only: A was factorised at construction
    add_linear_spring_forces(springs_, q.data(), f_.data());
  } else if (solver_ == Solver::ldlt) {  // the values of A through the indices found once
    s.ldl.assemble(springs_, setup_.hessian, dt2, q.data(), f_.data());
    add_anchors(s.ldl.u, [&](int p, double c) { s.ldl.add_diagonal(p, c); });
  } else {
    s.cgs.assemble(springs_, setup_.hessian, dt2, q.data(), f_.data());
    add_anchors(s.cgs.u, [&](int p, double c) { s.cgs.add_diagonal(p, c); });
  }
  if (gravity_term_)
    f_ += mg3_;  // 0 at the pinned coordinates, which the solve never reads
  phase(times_.assembly);
}

// ---------------------------------------------------------------------------------------------
// Stage 2: factorise (LDL^T: numerically only, the ordering and analysis were done once)
// ---------------------------------------------------------------------------------------------

std::optional<StepMatrixPivots> FastKernels::factorise() {
  Implicit& s = *imp_;
  std::optional<StepMatrixPivots> pivots;
  if (s.generic && solver_ == Solver::ldlt) {
    s.generic_ldlt.compute(s.generic_A);  // ordering + symbolic + numeric, every step
    pivots = step_matrix_pivots(s.generic_ldlt.vectorD(), s.generic_ldlt.info() == Eigen::Success);
  } else if (s.generic) {
    s.active_cg().set_preconditioner(s.cgs.B);
  } else if (solver_ == Solver::ldlt) {
    if (constant_) {
      pivots = s.constant_pivots;
    } else {
      s.ldlt.refactorise(s.ldl.B.A);
      pivots = step_matrix_pivots(s.ldlt.pivots(), s.ldlt.info() == Eigen::Success);
    }
  } else {
    s.cg_preconditioned = true;
    if (!constant_) {
      try {
        s.active_cg().set_preconditioner(s.cgs.B);
      } catch (const std::runtime_error&) {  // multigrid's coarsest matrix is indefinite:
        s.cg_preconditioned = false;          // handled in solve, as CG's own failure is
      }
    }
  }
  phase(times_.factorisation);
  return pivots;
}

// ---------------------------------------------------------------------------------------------
// Stage 3: solve, in the slots' order (the permutation and the reduction in one gather)
// ---------------------------------------------------------------------------------------------

bool FastKernels::solve(Eigen::VectorXd& q, Eigen::VectorXd& v) {
  Implicit& s = *imp_;
  const double dt = setup_.dt;
  if (solver_ == Solver::ldlt) {
    if (s.generic) {
      s.natural.gather(m3_, v, f_, dt);
      s.natural.x = s.generic_ldlt.solve(s.natural.b);
      s.natural.scatter(q, v, dt);
    } else {
      s.ldl.gather(m3_, v, f_, dt);
      s.ldl.x = s.ldlt.solve(s.ldl.b);
      s.ldl.scatter(q, v, dt);
    }
    s.residual = -1;  // computed on demand by last_residual()
    phase(times_.solve);
  } else if (!solve_cg(q, v)) {
    return false;
  }
  finish_step(q, v);
  return true;
}

// CG (the multigrid, block-Jacobi or Jacobi preconditioned), and its fall-back to LDL^T.
bool FastKernels::solve_cg(Eigen::VectorXd& q, Eigen::VectorXd& v) {
  Implicit& s = *imp_;
  const double dt = setup_.dt;
  PreconditionedCG& cg = s.active_cg();
  int it = -1;  // stays -1 when CG fails or could not be preconditioned
  if (s.generic) {
    s.cgs.gather(m3_, v, f_, dt);
    it = cg.solve(s.cgs.B, s.cgs.b, s.cgs.x, setup_.cg_tolerance, setup_.cg_max_iterations);
    if (it < 0)
      throw std::runtime_error("linearly-implicit step: CG failed (M - dt^2 K is not positive "
                               "definite, or no convergence)");
    s.cgs.scatter(q, v, dt);
  } else if (s.cg_preconditioned && s.cgs.u.identity() && setup_.skips.reduction) {
    // Nothing pinned: the unknowns are the coordinates, so CG runs on v itself (warm start
    // from v^t, the answer v^{t+1}); no gather, no scatter.
    s.cgs.b = m3_.cwiseProduct(v) + dt * f_;
    s.cgs.x = v;  // kept in case CG fails and the step is taken again
    it = cg.solve(s.cgs.B, s.cgs.b, v, setup_.cg_tolerance, setup_.cg_max_iterations);
    if (it >= 0) q += dt * v;
    else v = s.cgs.x;
  } else if (s.cg_preconditioned) {
    s.cgs.gather(m3_, v, f_, dt);
    it = cg.solve(s.cgs.B, s.cgs.b, s.cgs.x, setup_.cg_tolerance, setup_.cg_max_iterations);
    if (it >= 0) s.cgs.scatter(q, v, dt);
  }
  s.residual = cg.relative_residual();
  phase(times_.solve);
  if (it < 0 && !std::isfinite(s.residual)) {  // f or v no longer finite: so is the step's
    v.setConstant(std::numeric_limits<double>::quiet_NaN());  // answer, and the driver's
    return true;                                               // divergence rule says so
  }
  if (it < 0) {
    // M - dt^2 K is not positive definite (with the exact Hessian, a compressed spring makes
    // it so) or CG did not converge: the automatic choice falls back to LDL^T for good, and
    // the driver takes the step again (q, v unchanged).
    if (setup_.solver == Solver::automatic && s.ldl_built) {
      s.trial.cg_failed();
      follow_trial();
      return false;
    }
    throw std::runtime_error(
        "linearly-implicit step " + std::to_string(steps_ + 1) +
        ": CG failed (M - dt^2 K is not positive definite, or no convergence in " +
        std::to_string(setup_.cg_max_iterations) +
        " iterations); with compressed springs use Hessian::projected, or the LDLT solver");
  }
  times_.iterations += it;
  return true;
}

}  // namespace wb::sim
