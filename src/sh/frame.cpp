#include "sh/frame.h"

#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"

namespace isd::sh {
namespace {

[[noreturn]] void reject(const std::string& what) {
  throw isd::Error(isd::ExitCode::kUsage, "kernel rotation rejected: " + what);
}

}  // namespace

Vec3 shDirectionFromEquirect(double u, double v) {
  const double theta = std::numbers::pi * v;
  const double phi = std::numbers::pi - 2.0 * std::numbers::pi * u;
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}

Rotation makeRotation(Vec3 major, Vec3 minor, Vec3 centre) {
  if (!isFinite(major) || !isFinite(minor) || !isFinite(centre)) reject("non-finite entry (NaN or Inf)");
  const Vec3 cols[3] = {major, minor, centre};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double expected = i == j ? 1.0 : 0.0;
      if (std::abs(dot(cols[i], cols[j]) - expected) > kRotationTolerance)
        reject("columns are not orthonormal (|R^T R - I| entry " +
               std::to_string(std::abs(dot(cols[i], cols[j]) - expected)) + ")");
    }
  const double det = dot(cross(major, minor), centre);
  if (det < 0.0) reject("determinant is -1 (a reflection, not a rotation)");
  // Re-orthonormalise (Gram-Schmidt from the centre, which matters most) so rounding in the
  // input never leaks into the integral.
  const Vec3 c = normalize(centre);
  const Vec3 t = normalize(major - dot(major, c) * c);
  return {t, cross(c, t), c};
}

Rotation rotationFromCentreAndMajor(Vec3 centre, Vec3 major_hint) {
  if (!isFinite(centre) || !isFinite(major_hint)) reject("non-finite entry (NaN or Inf)");
  if (length(centre) == 0.0) reject("zero centre direction");
  const Vec3 c = normalize(centre);
  const Vec3 t = major_hint - dot(major_hint, c) * c;
  if (!(length(t) > 1e-12 * length(major_hint))) reject("major axis parallel to the centre");
  const Vec3 tu = normalize(t);
  return {tu, cross(c, tu), c};
}

}  // namespace isd::sh
