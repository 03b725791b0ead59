// Chapter 5 contract: one spring between two particles in 3D, and gravity on a particle.
// A spring joins x0 and x1; its generalised coordinates stack them, q = (x0, x1) in R^6.
// Equation numbers refer to chapters/05_springs_3d/README.md.
#pragma once

#include "wb/core.h"

namespace wb {

/// Kinetic energy of one particle, T_i = 1/2 v^T M_i v with the particle's 3x3 mass matrix
/// M_i = m I                                                                  (eq. 5.2)
/// @param[in] v  3-vector: the particle's velocity
/// @param[in] m  its mass, > 0
/// @return       T_i, a scalar >= 0
double particle_kinetic_energy(const Vector3d& v, double m);

/// Length of the spring from x0 to x1, l = |x1 - x0| = sqrt(dx^T dx), dx = x1 - x0  (eq. 5.3)
/// @param[in] x0, x1  3-vectors: the spring's end points
/// @return            l >= 0
double spring_length(const Vector3d& x0, const Vector3d& x1);

/// Potential energy of the spring, V = k/2 (l - l0)^2                          (eq. 5.4)
/// @param[in] x0, x1  3-vectors: the spring's end points
/// @param[in] l0      rest length, >= 0 (0: a linear spring)
/// @param[in] k       stiffness, > 0
/// @return            V >= 0, zero at the rest length
double spring_potential_energy(const Vector3d& x0, const Vector3d& x1, double l0, double k);

/// Gradient of the spring's potential with respect to q = (x0, x1)              (eq. 5.5)
/// @param[in] x0, x1  3-vectors: the spring's end points, x0 != x1
/// @param[in] l0      rest length, >= 0 (0: a linear spring)
/// @param[in] k       stiffness, > 0
/// @return            6-vector dV/dq = (dV/dx0, dV/dx1); the spring's force is minus it
Vector6d spring_gradient(const Vector3d& x0, const Vector3d& x1, double l0, double k);

/// Hessian of the spring's potential with respect to q = (x0, x1): 6x6, symmetric  (eq. 5.6)
/// @param[in] x0, x1  3-vectors: the spring's end points, x0 != x1
/// @param[in] l0      rest length, >= 0 (0: a linear spring)
/// @param[in] k       stiffness, > 0
/// @return            6x6 matrix d2V/dq2 (chapter 6's K_j is minus it)
Matrix6d spring_hessian(const Vector3d& x0, const Vector3d& x1, double l0, double k);

/// Potential energy of a particle in uniform gravity, V_g = -m g^T x            (eq. 5.8)
/// @param[in] x  3-vector: the particle's position
/// @param[in] m  its mass, > 0
/// @param[in] g  3-vector: the gravitational acceleration, e.g. (0, 0, -9.81)
/// @return       V_g, a scalar (it grows as the particle moves against g)
double gravity_potential_energy(const Vector3d& x, double m, const Vector3d& g);

/// Gradient of the gravity potential with respect to x, dV_g/dx                 (eq. 5.9)
/// @param[in] x  3-vector: the particle's position (gravity is uniform: x does not matter)
/// @param[in] m  its mass, > 0
/// @param[in] g  3-vector: the gravitational acceleration
/// @return       3-vector dV_g/dx; the force of gravity m g is minus it
Vector3d gravity_gradient(const Vector3d& x, double m, const Vector3d& g);

// Given (not exercises, chapters/05_springs_3d/given_projected_hessian.cpp): the projected
// spring Hessian, for stiff scenes whose compressed springs make M - dt^2 K indefinite.

/// The rest length whose exact Hessian is the projected one, min(l0, l)
/// @param[in] x0, x1  3-vectors: the spring's end points
/// @param[in] l0      rest length, >= 0 (0: a linear spring)
/// @return            l0 for a stretched spring (l >= l0), l for a compressed one
double projected_rest_length(const Vector3d& x0, const Vector3d& x1, double l0);

/// The spring's Hessian (eq. 5.6) with 1 - l0/l clamped at 0: positive semi-definite  (eq. 5.10)
/// @param[in] x0, x1, l0, k  as for spring_hessian
/// @return                   6x6 symmetric matrix: spring_hessian at the rest length min(l0, l)
Matrix6d projected_spring_hessian(const Vector3d& x0, const Vector3d& x1, double l0, double k);

}  // namespace wb
