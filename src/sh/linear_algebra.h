// The few dense linear-algebra kernels the decomposition needs, in double: symmetric eigenvalues
// (Householder tridiagonalisation + implicit QL), a Cholesky solve and an LU solve with partial
// pivoting. Sizes are at most (2L+1)^2 with L <= a few hundred, so plain O(n^3) code suffices.
#pragma once

#include <cstddef>
#include <vector>

namespace isd::sh {

// Row-major dense matrix.
struct Matrix {
  int rows = 0, cols = 0;
  std::vector<double> data;

  Matrix() = default;
  Matrix(int r, int c) : rows(r), cols(c), data(static_cast<std::size_t>(r) * c, 0.0) {}
  double& operator()(int r, int c) { return data[static_cast<std::size_t>(r) * cols + c]; }
  double operator()(int r, int c) const { return data[static_cast<std::size_t>(r) * cols + c]; }
};

// A A^T (rows x rows).
Matrix gramOfRows(const Matrix& a);

// Eigenvalues of a symmetric matrix, ascending.
std::vector<double> symmetricEigenvalues(const Matrix& symmetric);

// 2-norm condition number sigma_max / sigma_min of a matrix with rows <= cols, from the
// eigenvalues of A A^T (so values beyond ~1e8 only mean "numerically singular"); infinity when
// sigma_min is 0.
double conditionNumber(const Matrix& a);

// Solves S x = b for symmetric positive definite S; returns false if S is not (numerically) SPD.
bool choleskySolve(Matrix s, std::vector<double>& b);

// Solves A x = b for square A by LU with partial pivoting; returns false if A is singular.
bool luSolve(Matrix a, std::vector<double>& b);

// Multiple right-hand sides: overwrites the columns of `rhs` with the solutions.
bool choleskySolveColumns(const Matrix& s, Matrix& rhs);
bool luSolveColumns(const Matrix& a, Matrix& rhs);

}  // namespace isd::sh
