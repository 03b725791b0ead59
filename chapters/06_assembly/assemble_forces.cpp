// Exercise: assemble_forces (chapter 6). The contract is in assembly.h; the math in README.md.
#include "assembly.h"
#include "springs_3d.h"  // chapter 5's functions, which you may call

namespace wb {

VectorXd assemble_forces(const VectorXd& q, const Eigen::MatrixXi& E, const VectorXd& l0,
                         const VectorXd& k) {
  // Replace this line with your implementation.
  WB_NOT_IMPLEMENTED();
}

}  // namespace wb
