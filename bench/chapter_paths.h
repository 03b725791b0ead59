// The chapters' own code as the benchmarks run it: a mesh as chapter 3's Dynamics built from
// chapter 5-6 functions (the force assembled by assemble_forces every call, as a student's
// code does), for the chapter 3/4 steps and the given driver wb::integrate.
#pragma once

#include "assembly.h"
#include "integrator.h"
#include "simulate.h"
#include "springs_3d.h"
#include "wb/mesh.h"

#include <Eigen/Core>

namespace wb::bench {

/// M qddot = f(q) for a mesh under gravity: chapter 7's given adapter wb::mesh_dynamics (pinned
/// coordinates get no force; started at rest, they never move).
inline Dynamics chapter_mesh_dynamics(const Mesh& mesh, const Eigen::VectorXi& pinned,
                                      const Eigen::Vector3d& g) {
  // Dynamics has no dt (the run's own); K is the exact Jacobian df/dq, backward Euler's
  return mesh_dynamics(Scene(mesh, pinned, g, 1.0, 0.0, Hessian::exact));
}

}  // namespace wb::bench
