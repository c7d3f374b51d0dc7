// Gauss-Legendre nodes and weights, used for the kernel's SH coefficients (theta integral) and by
// the brute-force references and tests.
#pragma once

#include <vector>

namespace isd::sh {

struct QuadratureRule {
  std::vector<double> nodes;
  std::vector<double> weights;
};

// n-point Gauss-Legendre rule on [a, b]: exact for polynomials of degree 2n-1. Nodes by Newton
// iteration on P_n from the Chebyshev-like first guess cos(pi (i + 3/4)/(n + 1/2)), to ~1e-15.
QuadratureRule gaussLegendre(int n, double a = -1.0, double b = 1.0);

}  // namespace isd::sh
