// The fast simulator's linearly-implicit step (chapters 6-7): the solver trial of
// Solver::automatic, the generic path (Skips::pattern off), assembly through the indices found
// once, LDL^T or CG, and CG's fall-back to LDL^T.
#include "wb/sim/simulator.h"
#include "implicit_systems.h"

#include "wb/step_check.h"

#include "assembly.h"  // the textbook kernels of the generic path: chapters 6 and 7
#include "pins.h"

#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace wb::sim {

using namespace detail;

// ---------------------------------------------------------------------------------------------
// The check of the step's matrix (wb/step_check.h, as chapter 7's driver does it)
// ---------------------------------------------------------------------------------------------

// LDL^T solves an indefinite system without complaint, and the step it gives gains energy
// (with the exact Hessian, compressed springs make (1 + dt alpha) M - dt^2 K indefinite): the
// signs of D, a pass over 3n numbers after the factorisation, say so before the step is taken.
void Simulator::check_pivots(bool factorised, const Eigen::VectorXd& D) const {
  const StepMatrixPivots pivots = step_matrix_pivots(D, factorised);
  if (!pivots.positive_definite())
    throw IndefiniteStep(steps_ + 1, scene_.dt, pivots,
                         scene_.pinned.size() > 0 ? "P (M - dt^2 K) P^T" : "M - dt^2 K");
}

// ---------------------------------------------------------------------------------------------
// One linearly-implicit step
// ---------------------------------------------------------------------------------------------

void Simulator::implicit_step() {
  Implicit& s = *imp_;
  const double dt = scene_.dt, dt2 = dt * dt;
  const bool timed = scene_.time_phases;
  Clock::time_point t0 = timed ? Clock::now() : Clock::time_point{};
  const auto phase = [&](double& total) {
    if (!timed) return;
    const Clock::time_point t1 = Clock::now();
    total += std::chrono::duration<double>(t1 - t0).count();
    t0 = t1;
  };
  Solver solver = solver_;
  if (scene_.solver == Solver::automatic && steps_ < 9 && !s.cg_failed) {
    // the trial: 3 steps each of LDL^T, CG with the scene's preconditioner, CG with the other
    solver = steps_ < 3 ? Solver::ldlt : Solver::cg;
    s.use_other = steps_ >= 6;
    if (steps_ == 0 && s.cg_built && !s.constant) {
      // The multigrid hierarchy (its aggregates follow the coupling strengths it first sees,
      // and are kept) built from the first step's matrix, as for a scene that names it, rather
      // than at the trial's seventh step. (f_ is zeroed below: the forces assembled here go.)
      s.cgs.assemble(springs_, scene_.hessian, dt2, q_.data(), f_.data());
      s.cg.prepare(s.cgs.B);
      s.cg_other.prepare(s.cgs.B);
    }
  }
  solver_ = solver;
  // A linear scene's A, factorised once, holds while no anchor changes it: an anchored step,
  // and the first step after the last one, assemble and factorise A as any scene does.
  const bool constant = s.constant && anchors_.empty() && !s.constant_stale;
  s.constant_stale = s.constant && !anchors_.empty();
  // The anchors: their forces into f_, and their dt^2 k I into the diagonal block of each free
  // anchored vertex (its slot p in the unknowns u), written by add(p, dt^2 k).
  const auto add_anchors = [&](const Unknowns& u, auto&& add) {
    add_anchor_forces(anchors_, q_, f_);
    for (const Anchor& a : anchors_) {
      const int p = u.slot_of_vertex[static_cast<std::size_t>(a.vertex)];
      if (p >= 0) add(p, dt2 * a.k);
    }
  };

  f_.setZero();
  if (s.generic) {
    // Skips::pattern off: the pattern is found again every step. LDL^T: what most course
    // code does, and the chapters' own functions do (chapter 6's triplets, setFromTriplets,
    // chapter 7's reduction, SimplicialLDLT::compute); CG: its block pattern rebuilt (sorting
    // every row) before the values are written.
    if (solver == Solver::ldlt) {
      // the textbook kernels of the stage: chapter 6's assembly (eq. 6.4, 6.5: triplets,
      // setFromTriplets), the anchors, and P (M_step - dt^2 K) P^T with chapter 7's P
      const Mesh& mesh = scene_.mesh;
      Eigen::SparseMatrix<double> K =
          scene_.hessian == Hessian::projected ? assemble_projected_stiffness(q_, mesh.E, mesh.l0, mesh.k)
                                               : assemble_stiffness(q_, mesh.E, mesh.l0, mesh.k);
      f_ = assemble_forces(q_, mesh.E, mesh.l0, mesh.k);
      add_anchor_forces(anchors_, q_, f_);
      add_anchor_stiffness(anchors_, K);
      s.generic_A = s.generic_P * (s.generic_M - dt2 * K) * s.generic_P.transpose();
    } else {
      s.cgs.B = BlockCsr(springs_, s.cgs.u);
      s.cgs.assemble(springs_, scene_.hessian, dt2, q_.data(), f_.data());
      add_anchors(s.cgs.u, [&](int p, double c) { s.cgs.add_diagonal(p, c); });
    }
    if (gravity_term_)
      f_ += mg3_;  // 0 at the pinned coordinates, which the solve never reads
    phase(times_.assembly);
    if (solver == Solver::ldlt) {
      s.generic_ldlt.compute(s.generic_A);  // ordering + symbolic + numeric, every step
      check_pivots(s.generic_ldlt.info() == Eigen::Success, s.generic_ldlt.vectorD());
      phase(times_.factorisation);
      s.natural.gather(m3_, v_, f_, dt);
      s.natural.x = s.generic_ldlt.solve(s.natural.b);
      s.natural.scatter(q_, v_, dt);
      s.residual = -1;
    } else {
      s.active_cg().set_preconditioner(s.cgs.B);
      phase(times_.factorisation);
      s.cgs.gather(m3_, v_, f_, dt);
      const int it = s.active_cg().solve(s.cgs.B, s.cgs.b, s.cgs.x, scene_.cg_tolerance, scene_.cg_max_iterations);
      if (it < 0)
        throw std::runtime_error("linearly-implicit step: CG failed (M - dt^2 K is not positive "
                                 "definite, or no convergence)");
      times_.iterations += it;
      s.cgs.scatter(q_, v_, dt);
      s.residual = s.active_cg().relative_residual();
    }
    phase(times_.solve);
    return;
  }

  // 1. assembly: f and the values of A through the indices found once (or, for a linear
  //    scene, f only: A was factorised at construction).
  if (constant) {
    add_linear_spring_forces(springs_, q_.data(), f_.data());
  } else if (solver == Solver::ldlt) {
    s.ldl.assemble(springs_, scene_.hessian, dt2, q_.data(), f_.data());
    add_anchors(s.ldl.u, [&](int p, double c) { s.ldl.add_diagonal(p, c); });
  } else {
    s.cgs.assemble(springs_, scene_.hessian, dt2, q_.data(), f_.data());
    add_anchors(s.cgs.u, [&](int p, double c) { s.cgs.add_diagonal(p, c); });
  }
  if (gravity_term_)
    f_ += mg3_;  // 0 at the pinned coordinates, which the solve never reads
  phase(times_.assembly);

  if (solver == Solver::ldlt) {
    // 2. numeric factorisation only (the ordering and analysis were done once)
    if (!constant) {
      s.ldlt.refactorise(s.ldl.B.A);
      check_pivots(s.ldlt.info() == Eigen::Success, s.ldlt.pivots());
    }
    phase(times_.factorisation);
    // 3. solve, in the slots' order (the permutation and the reduction in one gather)
    s.ldl.gather(m3_, v_, f_, dt);
    s.ldl.x = s.ldlt.solve(s.ldl.b);
    s.ldl.scatter(q_, v_, dt);
    s.residual = -1;  // computed on demand by last_residual()
    phase(times_.solve);
  } else {
    PreconditionedCG& cg = s.active_cg();
    bool preconditioned = true;
    if (!constant) {
      try {
        cg.set_preconditioner(s.cgs.B);
      } catch (const std::runtime_error&) {  // multigrid's coarsest matrix is indefinite:
        preconditioned = false;               // handled below, as CG's own failure is
      }
    }
    phase(times_.factorisation);
    int it = -1;  // stays -1 when CG fails or could not be preconditioned
    if (preconditioned && s.cgs.u.identity() && scene_.skips.reduction) {
      // Nothing pinned: the unknowns are the coordinates, so CG runs on v itself (warm start
      // from v^t, the answer v^{t+1}); no gather, no scatter.
      s.cgs.b = m3_.cwiseProduct(v_) + dt * f_;
      s.cgs.x = v_;  // kept in case CG fails and the step is taken again
      it = cg.solve(s.cgs.B, s.cgs.b, v_, scene_.cg_tolerance, scene_.cg_max_iterations);
      if (it >= 0) q_ += dt * v_;
      else v_ = s.cgs.x;
    } else if (preconditioned) {
      s.cgs.gather(m3_, v_, f_, dt);
      it = cg.solve(s.cgs.B, s.cgs.b, s.cgs.x, scene_.cg_tolerance, scene_.cg_max_iterations);
      if (it >= 0) s.cgs.scatter(q_, v_, dt);
    }
    s.residual = cg.relative_residual();
    phase(times_.solve);
    if (it < 0 && !std::isfinite(s.residual))  // f or v no longer finite: the state diverged
      throw Diverged(name(scene_.integrator), steps_ + 1, dt, std::numeric_limits<double>::infinity());
    if (it < 0) {
      // M - dt^2 K is not positive definite (with the exact Hessian, a compressed spring makes
      // it so) or CG did not converge: the automatic choice falls back to LDL^T for good.
      if (scene_.solver == Solver::automatic && s.ldl_built) {
        solver_ = Solver::ldlt;
        s.cg_failed = true;
        implicit_step();
        return;
      }
      throw std::runtime_error(
          "linearly-implicit step " + std::to_string(steps_ + 1) +
          ": CG failed (M - dt^2 K is not positive definite, or no convergence in " +
          std::to_string(scene_.cg_max_iterations) +
          " iterations); with compressed springs use Hessian::projected, or the LDLT solver");
    }
    times_.iterations += it;
  }
}

}  // namespace wb::sim
