#include "sh/decomposition.h"

#include <cmath>
#include <string>

#include "core/error.h"
#include "sh/mirror_pairs.h"
#include "sh/sh_basis.h"
#include "sh/sh_eval.h"

namespace isd::sh {
namespace {

// P = M^T (M M^T)^-1 (minimum norm): solve (M M^T) X = M, then P = X^T. False if singular.
bool minimumNormOperator(const Matrix& m, Matrix& op) {
  Matrix x = m;
  if (!choleskySolveColumns(gramOfRows(m), x)) return false;
  op = Matrix(m.cols, m.rows);
  for (int r = 0; r < m.rows; ++r)
    for (int c = 0; c < m.cols; ++c) op(c, r) = x(r, c);
  return true;
}

// Mirror pairs: the orbit weights mu_l = Pbar_l Kbar_l spread over the lobes, the centre's whole
// and half of a pair's to each of its two lobes.
Matrix spreadOverLobes(const Matrix& orbit_op) {
  Matrix op(2 * orbit_op.rows - 1, orbit_op.cols);
  for (int c = 0; c < orbit_op.cols; ++c) {
    op(0, c) = orbit_op(0, c);
    for (int j = 1; j < orbit_op.rows; ++j) op(2 * j - 1, c) = op(2 * j, c) = 0.5 * orbit_op(j, c);
  }
  return op;
}

}  // namespace

ZonalSolver::ZonalSolver(std::vector<Vec3> directions, int lmax, DirectionUsage usage)
    : directions_(std::move(directions)), lmax_(lmax), usage_(usage) {
  if (usage == DirectionUsage::kMirrorPairs ? !isMirrorPairSet(directions_, lmax)
                                            : static_cast<int>(directions_.size()) < 2 * lmax + 1)
    throw isd::Error(isd::ExitCode::kInternal, std::string("direction set does not fit the ") + usageName(usage) +
                                                   " usage at L = " + std::to_string(lmax));
  operators_.resize(lmax + 1);
  for (int l = 0; l <= lmax; ++l) {
    const int rows = 2 * l + 1;
    Matrix op;
    bool ok = false;
    if (usage == DirectionUsage::kSquarePrefix) {
      Matrix inverse(rows, rows);
      for (int i = 0; i < rows; ++i) inverse(i, i) = 1.0;
      ok = luSolveColumns(zonalMatrix(directions_, l, rows), inverse);
      op = inverse;
    } else if (usage == DirectionUsage::kMinimumNorm) {
      ok = minimumNormOperator(zonalMatrix(directions_, l, 2 * lmax + 1), op);
    } else {
      Matrix orbit_op;
      ok = minimumNormOperator(symmetricZonalMatrix(directions_, l), orbit_op);
      if (ok) op = spreadOverLobes(orbit_op);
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
  const bool pairs = usage_ == DirectionUsage::kMirrorPairs;
  ZonalWeights weights;
  weights.lmax = lmax_;
  weights.directions = pairs ? static_cast<int>(directions_.size()) : 2 * lmax_ + 1;
  weights.w.assign(static_cast<size_t>(lmax_ + 1) * weights.directions, 0.0);
  const double scale = std::abs(kernel[0]);
  for (int l = 0; l <= lmax_; ++l) {
    const Matrix& op = operators_[l];
    // Pairs read the even cosine orders k = 2i; the other usages every order k = -l..l.
    auto order = [&](int i) { return pairs ? 2 * i : i - l; };
    if (pairs)
      for (int k = -l; k <= l; ++k)
        if ((k < 0 || k % 2 != 0) && std::abs(kernel[shIndex(l, k)]) > 1e-9 * scale)
          throw isd::Error(isd::ExitCode::kInternal, "kernel without the mirror symmetry given to the mirror-pair "
                                                     "decomposition (band " + std::to_string(l) + ", order " +
                                                     std::to_string(k) + ")");
    for (int m = 0; m < op.rows; ++m) {
      double sum = 0.0;
      for (int i = 0; i < op.cols; ++i) sum += op(m, i) * kernel[shIndex(l, order(i))];
      weights.w[static_cast<size_t>(l) * weights.directions + m] = sum;
    }
  }
  return weights;
}

std::vector<double> deltaKernelCoefficients(int lmax) {
  return evaluateSh(lmax, 0.0, 0.0, 1.0);
}

}  // namespace isd::sh
