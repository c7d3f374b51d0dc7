#include "sh/sh_projection.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <thread>

#include "core/error.h"
#include "sh/sh_eval.h"

namespace isd::sh {
namespace {

constexpr double kPi = std::numbers::pi;

int resolveThreads(int requested, int rows) {
  int threads = requested > 0 ? requested
                              : std::clamp(static_cast<int>(std::thread::hardware_concurrency()), 1, 8);
  return std::clamp(threads, 1, std::max(rows, 1));
}

// Runs body(first_row, end_row, worker) on `threads` contiguous row ranges in parallel.
template <typename Body>
void forRowRanges(int rows, int threads, Body&& body) {
  std::vector<std::thread> workers;
  for (int t = 0; t < threads; ++t) {
    const int first = rows * t / threads, end = rows * (t + 1) / threads;
    if (t + 1 == threads) {
      body(first, end, t);
    } else {
      workers.emplace_back([&body, first, end, t] { body(first, end, t); });
    }
  }
  for (std::thread& worker : workers) worker.join();
}

// cos(m phi_j), sin(m phi_j) for m = 0..lmax, j = 0..width-1, phi_j = pi - 2 pi (j+1/2)/W.
struct AzimuthTables {
  std::vector<double> cosines, sines;  // [m * width + j]
  AzimuthTables(int lmax, int width) : cosines((lmax + 1) * static_cast<size_t>(width)), sines(cosines.size()) {
    for (int m = 0; m <= lmax; ++m)
      for (int j = 0; j < width; ++j) {
        // Reduce m*phi exactly in integers first: m (2j+1) mod 2W keeps the argument small.
        const long long turns = (static_cast<long long>(m) * (2 * j + 1)) % (2LL * width);
        const double angle = m * kPi - kPi * static_cast<double>(turns) / width;
        cosines[m * static_cast<size_t>(width) + j] = std::cos(angle);
        sines[m * static_cast<size_t>(width) + j] = std::sin(angle);
      }
  }
};

}  // namespace

std::vector<double> rowWeights(int height, RowQuadrature rule) {
  std::vector<double> weights(height);
  for (int i = 0; i < height; ++i) {
    const double theta = kPi * (i + 0.5) / height;
    if (rule == RowQuadrature::kArea) {
      weights[i] = std::cos(kPi * i / height) - std::cos(kPi * (i + 1.0) / height);
    } else {
      double sum = 0.0;
      for (int k = 1; k <= height / 2; ++k) sum += std::cos(2.0 * k * theta) / (4.0 * k * k - 1.0);
      weights[i] = 2.0 / height * (1.0 - 2.0 * sum);
    }
  }
  return weights;
}

ShCoefficientsRGB projectEquirect(const ImageRGB& image, int lmax, RowQuadrature rule,
                                  int thread_count) {
  if (image.empty()) throw isd::Error(isd::ExitCode::kUsage, "SH projection of an empty image");
  if (lmax < 0 || lmax > kMaxDegree)
    throw isd::Error(isd::ExitCode::kUsage, "SH projection: lmax " + std::to_string(lmax) + " out of range");
  for (float value : image.texels)
    if (!std::isfinite(value))
      throw isd::Error(isd::ExitCode::kBadEnvmap, "SH projection: envmap has a non-finite texel");
  const int width = image.width, height = image.height;
  const AzimuthTables tables(lmax, width);
  const std::vector<double> weights = rowWeights(height, rule);
  const ShEvaluator<double> evaluator(lmax);
  const int threads = resolveThreads(thread_count, height);
  std::vector<ShCoefficientsRGB> partial(threads, ShCoefficientsRGB(lmax, Window::kNone));

  forRowRanges(height, threads, [&](int first_row, int end_row, int worker) {
    std::vector<double> planar(3 * static_cast<size_t>(width));
    std::vector<double> fourier_cos(3 * (lmax + 1)), fourier_sin(3 * (lmax + 1));
    std::vector<double> legendre(legendreCount(lmax));
    auto& sums = partial[worker].rgb;
    for (int row = first_row; row < end_row; ++row) {
      for (int j = 0; j < width; ++j)
        for (int c = 0; c < 3; ++c) planar[c * width + j] = image.at(j, row)[c];
      // Per-row Fourier sums G(m) = (2 pi/W) sum_j E_j (cos, sin)(m phi_j).
      for (int m = 0; m <= lmax; ++m) {
        const double* cosines = &tables.cosines[m * static_cast<size_t>(width)];
        const double* sines = &tables.sines[m * static_cast<size_t>(width)];
        for (int c = 0; c < 3; ++c) {
          const double* values = &planar[c * static_cast<size_t>(width)];
          double sum_cos = 0.0, sum_sin = 0.0;
          for (int j = 0; j < width; ++j) {
            sum_cos += values[j] * cosines[j];
            sum_sin += values[j] * sines[j];
          }
          fourier_cos[3 * m + c] = sum_cos * (2.0 * kPi / width);
          fourier_sin[3 * m + c] = sum_sin * (2.0 * kPi / width);
        }
      }
      // Legendre sums e_l^{+-m} += w_i sqrt2 Pbar_l^m(cos theta_i) G(m).
      const double theta = kPi * (row + 0.5) / height;
      evaluator.legendre(std::cos(theta), std::sin(theta), legendre.data());
      for (int l = 0; l <= lmax; ++l)
        for (int m = 0; m <= l; ++m) {
          const double scale = weights[row] * legendre[legendreIndex(l, m)] * (m == 0 ? 1.0 : std::numbers::sqrt2);
          for (int c = 0; c < 3; ++c) {
            sums[shIndex(l, m)][c] += scale * fourier_cos[3 * m + c];
            if (m > 0) sums[shIndex(l, -m)][c] += scale * fourier_sin[3 * m + c];
          }
        }
    }
  });

  ShCoefficientsRGB result(lmax, Window::kNone);
  for (const ShCoefficientsRGB& part : partial)
    for (size_t i = 0; i < result.rgb.size(); ++i)
      for (int c = 0; c < 3; ++c) result.rgb[i][c] += part.rgb[i][c];
  return result;
}

ImageRGB reconstructEquirect(const ShCoefficientsRGB& coefficients, int width, int height,
                             int thread_count) {
  validateCoefficients(coefficients, "SH reconstruction");
  if (width <= 0 || height <= 0)
    throw isd::Error(isd::ExitCode::kUsage, "SH reconstruction: image size must be positive");
  const int lmax = coefficients.lmax;
  const AzimuthTables tables(lmax, width);
  const ShEvaluator<double> evaluator(lmax);
  ImageRGB image(width, height);
  const int threads = resolveThreads(thread_count, height);

  forRowRanges(height, threads, [&](int first_row, int end_row, int) {
    std::vector<double> legendre(legendreCount(lmax));
    std::vector<double> amp_cos(3 * (lmax + 1)), amp_sin(3 * (lmax + 1));
    std::vector<double> row_values(3 * static_cast<size_t>(width));
    for (int row = first_row; row < end_row; ++row) {
      const double theta = kPi * (row + 0.5) / height;
      evaluator.legendre(std::cos(theta), std::sin(theta), legendre.data());
      std::fill(amp_cos.begin(), amp_cos.end(), 0.0);
      std::fill(amp_sin.begin(), amp_sin.end(), 0.0);
      for (int l = 0; l <= lmax; ++l)
        for (int m = 0; m <= l; ++m) {
          const double scale = legendre[legendreIndex(l, m)] * (m == 0 ? 1.0 : std::numbers::sqrt2);
          for (int c = 0; c < 3; ++c) {
            amp_cos[3 * m + c] += scale * coefficients.rgb[shIndex(l, m)][c];
            if (m > 0) amp_sin[3 * m + c] += scale * coefficients.rgb[shIndex(l, -m)][c];
          }
        }
      std::fill(row_values.begin(), row_values.end(), 0.0);
      for (int m = 0; m <= lmax; ++m) {
        const double* cosines = &tables.cosines[m * static_cast<size_t>(width)];
        const double* sines = &tables.sines[m * static_cast<size_t>(width)];
        for (int c = 0; c < 3; ++c) {
          double* values = &row_values[c * static_cast<size_t>(width)];
          const double a = amp_cos[3 * m + c], b = amp_sin[3 * m + c];
          for (int j = 0; j < width; ++j) values[j] += a * cosines[j] + b * sines[j];
        }
      }
      for (int j = 0; j < width; ++j)
        for (int c = 0; c < 3; ++c) image.at(j, row)[c] = static_cast<float>(row_values[c * width + j]);
    }
  });
  return image;
}

}  // namespace isd::sh
