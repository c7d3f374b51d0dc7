#include "sh/window.h"

#include <cmath>
#include <numbers>

#include "core/error.h"

namespace isd::sh {

double windowFactor(Window window, int l, int lmax) {
  const double t = std::numbers::pi * l / (lmax + 1.0);
  switch (window) {
    case Window::kNone:
      return 1.0;
    case Window::kHann:
      return 0.5 * (1.0 + std::cos(t));
    case Window::kLanczos:
      return l == 0 ? 1.0 : std::sin(t) / t;
  }
  return 1.0;
}

std::vector<double> windowFactors(Window window, int lmax) {
  std::vector<double> factors(lmax + 1);
  for (int l = 0; l <= lmax; ++l) factors[l] = windowFactor(window, l, lmax);
  return factors;
}

const char* windowName(Window window) {
  switch (window) {
    case Window::kNone:
      return "none";
    case Window::kHann:
      return "hann";
    case Window::kLanczos:
      return "lanczos";
  }
  return "none";
}

Window parseWindow(const std::string& name) {
  if (name == "none") return Window::kNone;
  if (name == "hann") return Window::kHann;
  if (name == "lanczos") return Window::kLanczos;
  throw isd::Error(isd::ExitCode::kUsage,
                   "unknown window '" + name + "' (expected none, hann or lanczos)");
}

}  // namespace isd::sh
