// GCC 12 warns inside Eigen's AVX-512 matrix-vector kernels that a register "may be used
// uninitialized": a false positive in its own intrinsics' headers (as in stereo/relaxation.cc).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/Cholesky>

#include "rayset/capture/normal_equations.h"

namespace rayset::capture {

Eigen::VectorXd SolveNormalEquations(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  return a.ldlt().solve(b);
}

}  // namespace rayset::capture
#pragma GCC diagnostic pop
