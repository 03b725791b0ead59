// Private to sim/: the fast kernels' energy safeguard (Setup::max_newton_iterations > 1):
// after a linearly-implicit step that raised the total energy, further Newton iterations of
// backward Euler with a line search (newton_safeguard.cpp). It owns its LDL^T, so that it
// never disturbs the step's own solver path.
#pragma once

#include "implicit_systems.h"
#include "solver_paths.h"

namespace wb::sim::detail {

class EnergySafeguard {
 public:
  /// mg3: per coordinate, m g (0 at the pinned ones).
  EnergySafeguard(const PathScene& scene, const Eigen::VectorXd& mg3);
  /// Before the step: the state and the energy it starts from.
  void start(const Eigen::VectorXd& q, const Eigen::VectorXd& v);
  /// After the step: Newton iterations while the energy is above the start's; the number done.
  int apply(Eigen::VectorXd& q, Eigen::VectorXd& v);

 private:
  PathScene s_;
  const Eigen::VectorXd& mg3_;
  LdlSystem ldl_;
  OrderedLDLT ldlt_;
  double energy_before_ = 0;
  Eigen::VectorXd q_old_, v_old_, du_, xt_, f_;
};

}  // namespace wb::sim::detail
