#include "sh/linear_algebra.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace isd::sh {

Matrix gramOfRows(const Matrix& a) {
  Matrix g(a.rows, a.rows);
  for (int i = 0; i < a.rows; ++i)
    for (int j = 0; j <= i; ++j) {
      double sum = 0.0;
      const double* ri = &a.data[static_cast<size_t>(i) * a.cols];
      const double* rj = &a.data[static_cast<size_t>(j) * a.cols];
      for (int k = 0; k < a.cols; ++k) sum += ri[k] * rj[k];
      g(i, j) = g(j, i) = sum;
    }
  return g;
}

std::vector<double> symmetricEigenvalues(const Matrix& symmetric) {
  const int n = symmetric.rows;
  Matrix a = symmetric;
  // 1. Householder reduction to tridiagonal form: for column k, reflect x = A[k+1:, k] onto
  // alpha e_1, applying H = I - 2 v v^T to the trailing block as B - 2 v q^T - 2 q v^T with
  // p = B v, q = p - (v^T p) v.
  std::vector<double> v(n), p(n);
  for (int k = 0; k + 2 < n; ++k) {
    double norm = 0.0;
    for (int i = k + 1; i < n; ++i) norm += a(i, k) * a(i, k);
    norm = std::sqrt(norm);
    if (norm == 0.0) continue;
    const double alpha = a(k + 1, k) > 0 ? -norm : norm;
    double v_norm = 0.0;
    for (int i = k + 1; i < n; ++i) {
      v[i] = a(i, k) - (i == k + 1 ? alpha : 0.0);
      v_norm += v[i] * v[i];
    }
    v_norm = std::sqrt(v_norm);
    if (v_norm == 0.0) continue;
    for (int i = k + 1; i < n; ++i) v[i] /= v_norm;
    double vp = 0.0;
    for (int i = k + 1; i < n; ++i) {
      double sum = 0.0;
      for (int j = k + 1; j < n; ++j) sum += a(i, j) * v[j];
      p[i] = sum;
      vp += v[i] * sum;
    }
    for (int i = k + 1; i < n; ++i) p[i] -= vp * v[i];  // now q
    for (int i = k + 1; i < n; ++i)
      for (int j = k + 1; j < n; ++j) a(i, j) -= 2.0 * (v[i] * p[j] + p[i] * v[j]);
    a(k + 1, k) = a(k, k + 1) = alpha;
    for (int i = k + 2; i < n; ++i) a(i, k) = a(k, i) = 0.0;
  }
  std::vector<double> d(n), e(n, 0.0);  // e[i] couples i and i+1
  for (int i = 0; i < n; ++i) d[i] = a(i, i);
  for (int i = 0; i + 1 < n; ++i) e[i] = a(i + 1, i);

  // 2. Implicit QL with Wilkinson-like shifts on the tridiagonal matrix.
  const double eps = std::numeric_limits<double>::epsilon();
  for (int l = 0; l < n; ++l) {
    for (int iteration = 0; iteration < 60; ++iteration) {
      int m = l;
      for (; m + 1 < n; ++m)
        if (std::abs(e[m]) <= eps * (std::abs(d[m]) + std::abs(d[m + 1]))) break;
      if (m == l) break;
      double g = (d[l + 1] - d[l]) / (2.0 * e[l]);
      double r = std::hypot(g, 1.0);
      g = d[m] - d[l] + e[l] / (g + std::copysign(r, g));
      double s = 1.0, c = 1.0, shift = 0.0;
      bool deflated = false;
      for (int i = m - 1; i >= l; --i) {
        const double f = s * e[i], b = c * e[i];
        r = std::hypot(f, g);
        e[i + 1] = r;
        if (r == 0.0) {  // underflow: split the matrix here and restart
          d[i + 1] -= shift;
          e[m] = 0.0;
          deflated = true;
          break;
        }
        s = f / r;
        c = g / r;
        g = d[i + 1] - shift;
        r = (d[i] - g) * s + 2.0 * c * b;
        shift = s * r;
        d[i + 1] = g + shift;
        g = c * r - b;
      }
      if (deflated) continue;
      d[l] -= shift;
      e[l] = g;
      e[m] = 0.0;
    }
  }
  std::sort(d.begin(), d.end());
  return d;
}

double conditionNumber(const Matrix& a) {
  const std::vector<double> eigenvalues = symmetricEigenvalues(gramOfRows(a));
  const double smallest = std::max(eigenvalues.front(), 0.0), largest = eigenvalues.back();
  if (smallest <= 0.0) return std::numeric_limits<double>::infinity();
  return std::sqrt(largest / smallest);
}

namespace {

// In-place Cholesky factor S = L L^T (L in the lower triangle); false if not SPD.
bool choleskyFactor(Matrix& s) {
  const int n = s.rows;
  for (int j = 0; j < n; ++j) {
    double diagonal = s(j, j);
    for (int k = 0; k < j; ++k) diagonal -= s(j, k) * s(j, k);
    if (!(diagonal > 0.0)) return false;
    const double root = std::sqrt(diagonal);
    s(j, j) = root;
    for (int i = j + 1; i < n; ++i) {
      double sum = s(i, j);
      for (int k = 0; k < j; ++k) sum -= s(i, k) * s(j, k);
      s(i, j) = sum / root;
    }
  }
  return true;
}

void choleskySubstitute(const Matrix& factor, std::vector<double>& b) {
  const int n = factor.rows;
  for (int i = 0; i < n; ++i) {  // L y = b
    double sum = b[i];
    for (int k = 0; k < i; ++k) sum -= factor(i, k) * b[k];
    b[i] = sum / factor(i, i);
  }
  for (int i = n - 1; i >= 0; --i) {  // L^T x = y
    double sum = b[i];
    for (int k = i + 1; k < n; ++k) sum -= factor(k, i) * b[k];
    b[i] = sum / factor(i, i);
  }
}

}  // namespace

bool choleskySolve(Matrix s, std::vector<double>& b) {
  if (!choleskyFactor(s)) return false;
  choleskySubstitute(s, b);
  return true;
}

bool luSolve(Matrix a, std::vector<double>& b) {
  const int n = a.rows;
  for (int k = 0; k < n; ++k) {
    int pivot = k;
    for (int i = k + 1; i < n; ++i)
      if (std::abs(a(i, k)) > std::abs(a(pivot, k))) pivot = i;
    if (a(pivot, k) == 0.0) return false;
    if (pivot != k) {
      for (int j = 0; j < n; ++j) std::swap(a(k, j), a(pivot, j));
      std::swap(b[k], b[pivot]);
    }
    for (int i = k + 1; i < n; ++i) {
      const double factor = a(i, k) / a(k, k);
      if (factor == 0.0) continue;
      for (int j = k; j < n; ++j) a(i, j) -= factor * a(k, j);
      b[i] -= factor * b[k];
    }
  }
  for (int i = n - 1; i >= 0; --i) {
    double sum = b[i];
    for (int j = i + 1; j < n; ++j) sum -= a(i, j) * b[j];
    b[i] = sum / a(i, i);
  }
  return true;
}

namespace {

template <typename Solve>
bool solveColumns(Matrix& rhs, Solve&& solve) {
  std::vector<double> column(rhs.rows);
  for (int c = 0; c < rhs.cols; ++c) {
    for (int r = 0; r < rhs.rows; ++r) column[r] = rhs(r, c);
    if (!solve(column)) return false;
    for (int r = 0; r < rhs.rows; ++r) rhs(r, c) = column[r];
  }
  return true;
}

}  // namespace

bool choleskySolveColumns(const Matrix& s, Matrix& rhs) {
  Matrix factor = s;
  if (!choleskyFactor(factor)) return false;
  return solveColumns(rhs, [&](std::vector<double>& b) {
    choleskySubstitute(factor, b);
    return true;
  });
}

// Column by column, refactoring each time: only used for square prefix bands (n = 2l+1), once
// per band per table.
bool luSolveColumns(const Matrix& a, Matrix& rhs) {
  return solveColumns(rhs, [&](std::vector<double>& b) { return luSolve(a, b); });
}

}  // namespace isd::sh
