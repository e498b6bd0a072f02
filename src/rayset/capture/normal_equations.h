#pragma once

#include <Eigen/Core>

namespace rayset::capture {

// Solves the symmetric positive (semi-)definite system a x = b of a least-squares fit's normal
// equations (LDLᵀ with pivoting).
Eigen::VectorXd SolveNormalEquations(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace rayset::capture
