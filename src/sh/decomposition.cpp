#include "sh/decomposition.h"

#include <string>

#include "core/error.h"
#include "sh/sh_basis.h"
#include "sh/sh_eval.h"

namespace isd::sh {

ZonalSolver::ZonalSolver(std::vector<Vec3> directions, int lmax, DirectionUsage usage)
    : directions_(std::move(directions)), lmax_(lmax), usage_(usage) {
  if (static_cast<int>(directions_.size()) < 2 * lmax + 1)
    throw isd::Error(isd::ExitCode::kInternal, "direction set smaller than 2L+1");
  operators_.resize(lmax + 1);
  for (int l = 0; l <= lmax; ++l) {
    const int rows = 2 * l + 1;
    const int columns = usage == DirectionUsage::kSquarePrefix ? rows : 2 * lmax + 1;
    const Matrix m = zonalMatrix(directions_, l, columns);
    Matrix op(columns, rows);
    bool ok = false;
    if (usage == DirectionUsage::kSquarePrefix) {
      Matrix inverse(rows, rows);
      for (int i = 0; i < rows; ++i) inverse(i, i) = 1.0;
      ok = luSolveColumns(m, inverse);
      op = inverse;
    } else {
      // P_l = M^T (M M^T)^-1: solve (M M^T) X = M, then P_l = X^T.
      Matrix x = m;
      ok = choleskySolveColumns(gramOfRows(m), x);
      for (int r = 0; r < rows; ++r)
        for (int c = 0; c < columns; ++c) op(c, r) = x(r, c);
    }
    if (!ok)
      throw isd::Error(isd::ExitCode::kInternal, "zonal matrix M_" + std::to_string(l) + " is singular");
    const double pi_l = zonalFactor(l);
    for (double& v : op.data) v *= pi_l;
    operators_[l] = std::move(op);
  }
}

ZonalWeights ZonalSolver::solve(const std::vector<double>& kernel) const {
  if (static_cast<int>(kernel.size()) < shCount(lmax_))
    throw isd::Error(isd::ExitCode::kInternal, "kernel coefficient vector shorter than (L+1)^2");
  ZonalWeights weights;
  weights.lmax = lmax_;
  const int stride = 2 * lmax_ + 1;
  weights.w.assign(static_cast<size_t>(lmax_ + 1) * stride, 0.0);
  for (int l = 0; l <= lmax_; ++l) {
    const Matrix& op = operators_[l];
    for (int m = 0; m < op.rows; ++m) {
      double sum = 0.0;
      for (int k = 0; k < op.cols; ++k) sum += op(m, k) * kernel[shIndex(l, k - l)];
      weights.w[static_cast<size_t>(l) * stride + m] = sum;
    }
  }
  return weights;
}

std::vector<double> deltaKernelCoefficients(int lmax) {
  return evaluateSh(lmax, 0.0, 0.0, 1.0);
}

}  // namespace isd::sh
