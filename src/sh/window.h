// Band windows (sigma factors) against Gibbs ringing, docs/background.md section 5 and Sloan,
// "Stupid SH tricks" (GDC 2008): coefficient band l of an expansion truncated at L is scaled by
//   none:    1
//   hann:    (1 + cos(pi l/(L+1))) / 2
//   lanczos: sinc(l/(L+1)) = sin(pi l/(L+1)) / (pi l/(L+1))
// The project default is Hann (kDefaultWindow): at L = 15 an unwindowed sharp envmap rings more
// than 10% below zero and Hann brings that near 2% (measured in docs/stability.md); a mirror
// reflection of a sharp sun is where ringing shows most.
#pragma once

#include <string>
#include <vector>

namespace isd::sh {

enum class Window { kNone, kHann, kLanczos };

constexpr Window kDefaultWindow = Window::kHann;

double windowFactor(Window window, int l, int lmax);
std::vector<double> windowFactors(Window window, int lmax);  // l = 0..lmax
const char* windowName(Window window);                       // "none", "hann", "lanczos"
// Throws isd::Error(kUsage) for anything but the three names.
Window parseWindow(const std::string& name);

}  // namespace isd::sh
