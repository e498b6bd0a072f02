#include "rayset/capture/normal_equations.h"

#include <Eigen/Cholesky>

namespace rayset::capture {

Eigen::VectorXd SolveNormalEquations(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  return a.ldlt().solve(b);
}

}  // namespace rayset::capture
