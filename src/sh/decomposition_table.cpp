#include "sh/decomposition_table.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <string>
#include <thread>

#include "core/error.h"
#include "sh/kernel.h"

namespace isd::sh {
namespace {

constexpr char kMagic[8] = {'I', 'S', 'D', 'Z', 'T', 'A', 'B', '\0'};
constexpr uint32_t kVersion = 1;

uint64_t directionHash(const std::vector<Vec3>& directions) {
  uint64_t hash = fnv1a64(nullptr, 0);
  for (const Vec3& d : directions) {
    const double xyz[3] = {d.x, d.y, d.z};
    hash = fnv1a64(xyz, sizeof xyz, hash);
  }
  return hash;
}

struct Writer {
  std::vector<uint8_t> bytes;
  template <typename T>
  void put(const T& value) {
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
};

struct Reader {
  const std::vector<uint8_t>& bytes;
  size_t offset = 0;
  template <typename T>
  bool get(T& value) {
    if (bytes.size() - offset < sizeof(T) || offset > bytes.size()) return false;
    std::memcpy(&value, bytes.data() + offset, sizeof(T));
    offset += sizeof(T);
    return true;
  }
};

}  // namespace

uint64_t fnv1a64(const void* data, size_t size, uint64_t hash) {
  const auto* p = static_cast<const uint8_t*>(data);
  for (size_t i = 0; i < size; ++i) {
    hash ^= p[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

void validateTableParams(const DecompositionTableParams& p) {
  auto fail = [](const std::string& what) { throw isd::Error(isd::ExitCode::kUsage, "decomposition table: " + what); };
  if (p.lmax < 0 || p.lmax > kMaxDirectionDegree) fail("lmax " + std::to_string(p.lmax) + " out of range");
  if (p.sigma_count < 2 || p.aspect_count < 2) fail("grid needs at least 2 x 2 cells");
  if (!std::isfinite(p.sigma_min) || !std::isfinite(p.sigma_max) || !(p.sigma_min > 0.0) ||
      !(p.sigma_max > p.sigma_min))
    fail("sigma range must satisfy 0 < sigma_min < sigma_max");
  if (!(p.aspect_min > 0.0 && p.aspect_min < 1.0)) fail("aspect_min must be in (0, 1)");
}

double DecompositionTable::gridSigma(int i) const {
  const double t = static_cast<double>(i) / (params.sigma_count - 1);
  return std::exp(std::log(params.sigma_min) + t * (std::log(params.sigma_max) - std::log(params.sigma_min)));
}

double DecompositionTable::gridAspect(int j) const {
  return params.aspect_min + (1.0 - params.aspect_min) * j / (params.aspect_count - 1);
}

std::vector<float> DecompositionTable::gpuWeights() const { return std::vector<float>(weights.begin(), weights.end()); }

std::vector<float> DecompositionTable::gpuDirections() const {
  std::vector<float> xyz;
  for (const Vec3& d : directions) xyz.insert(xyz.end(), {float(d.x), float(d.y), float(d.z)});
  return xyz;
}

ZonalWeights DecompositionTable::lookup(double sigma_major, double aspect) const {
  if (!std::isfinite(sigma_major) || !std::isfinite(aspect))
    throw isd::Error(isd::ExitCode::kUsage, "kernel lookup with a non-finite width or aspect");
  if (sigma_major < 0.0 || !(aspect > 0.0) || aspect > 1.0 + 1e-12)
    throw isd::Error(isd::ExitCode::kUsage, "kernel lookup needs sigma_major >= 0 and aspect in (0, 1]");
  const size_t per_cell = weightsPerCell();
  ZonalWeights result;
  result.lmax = params.lmax;
  result.directions = static_cast<int>(directions.size());
  result.w.assign(per_cell, 0.0);
  auto accumulate = [&](int cell, double factor) {
    if (factor == 0.0) return;
    const double* src = &weights[cell * per_cell];
    for (size_t i = 0; i < per_cell; ++i) result.w[i] += factor * src[i];
  };
  // Aspect row position.
  const double a = std::clamp((aspect - params.aspect_min) / (1.0 - params.aspect_min), 0.0, 1.0) *
                   (params.aspect_count - 1);
  const int j0 = std::min(static_cast<int>(a), params.aspect_count - 2);
  const double ta = a - j0;
  auto column = [&](int i, double factor) {
    accumulate(j0 * params.sigma_count + i, factor * (1.0 - ta));
    accumulate((j0 + 1) * params.sigma_count + i, factor * ta);
  };
  if (sigma_major < params.sigma_min) {
    const double t = (sigma_major / params.sigma_min) * (sigma_major / params.sigma_min);
    accumulate(deltaCell(), 1.0 - t);
    column(0, t);
    return result;
  }
  const double s = std::clamp((std::log(sigma_major) - std::log(params.sigma_min)) /
                                  (std::log(params.sigma_max) - std::log(params.sigma_min)), 0.0, 1.0) *
                   (params.sigma_count - 1);
  const int i0 = std::min(static_cast<int>(s), params.sigma_count - 2);
  const double ts = s - i0;
  column(i0, 1.0 - ts);
  column(i0 + 1, ts);
  return result;
}

DecompositionTable buildDecompositionTable(const DecompositionTableParams& params, int threads) {
  validateTableParams(params);
  DecompositionTable table;
  table.params = params;
  table.directions = directionsFor(params.lmax, params.usage);
  const ZonalSolver solver(table.directions, params.lmax, params.usage);
  const size_t per_cell = table.weightsPerCell();
  table.weights.assign((table.cellCount() + 1) * per_cell, 0.0);
  std::vector<double> convergence(table.cellCount(), 0.0);
  std::atomic<int> next{0};
  auto work = [&] {
    for (int cell; (cell = next++) < table.cellCount();) {
      const int i = cell % params.sigma_count, j = cell / params.sigma_count;
      const double sigma = table.gridSigma(i);
      const KernelCoefficients k = kernelShCoefficients({sigma, sigma * table.gridAspect(j)}, params.lmax);
      const ZonalWeights w = solver.solve(k.values);
      std::copy(w.w.begin(), w.w.end(), table.weights.begin() + cell * per_cell);
      convergence[cell] = k.convergence;
    }
  };
  const int count = threads > 0 ? threads : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  std::vector<std::thread> pool;
  for (int t = 1; t < count; ++t) pool.emplace_back(work);
  work();
  for (std::thread& thread : pool) thread.join();
  const ZonalWeights delta = solver.solve(deltaKernelCoefficients(params.lmax));
  std::copy(delta.w.begin(), delta.w.end(), table.weights.begin() + table.deltaCell() * per_cell);
  table.worst_convergence = *std::max_element(convergence.begin(), convergence.end());
  return table;
}

std::vector<uint8_t> serializeTable(const DecompositionTable& table) {
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(kVersion);
  const DecompositionTableParams& p = table.params;
  w.put(int32_t(p.lmax));
  w.put(int32_t(p.sigma_count));
  w.put(int32_t(p.aspect_count));
  w.put(int32_t(p.usage));
  w.put(p.sigma_min);
  w.put(p.sigma_max);
  w.put(p.aspect_min);
  w.put(table.worst_convergence);
  w.put(directionHash(table.directions));
  w.put(uint64_t(table.directions.size()));
  w.put(uint64_t(table.weights.size()));
  for (const Vec3& d : table.directions) {
    w.put(d.x);
    w.put(d.y);
    w.put(d.z);
  }
  for (double v : table.weights) w.put(v);
  w.put(fnv1a64(w.bytes.data(), w.bytes.size()));
  return w.bytes;
}

std::optional<DecompositionTable> deserializeTable(const std::vector<uint8_t>& bytes,
                                                   const DecompositionTableParams& expected) {
  if (bytes.size() < sizeof(uint64_t)) return std::nullopt;
  const size_t body = bytes.size() - sizeof(uint64_t);
  uint64_t stored_checksum;
  std::memcpy(&stored_checksum, bytes.data() + body, sizeof stored_checksum);
  if (stored_checksum != fnv1a64(bytes.data(), body)) return std::nullopt;
  Reader r{bytes};
  char magic[8];
  for (char& c : magic)
    if (!r.get(c)) return std::nullopt;
  uint32_t version;
  int32_t lmax, sigma_count, aspect_count, usage;
  DecompositionTable table;
  uint64_t hash, direction_count, weight_count;
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0 || !r.get(version) || version != kVersion) return std::nullopt;
  if (!r.get(lmax) || !r.get(sigma_count) || !r.get(aspect_count) || !r.get(usage)) return std::nullopt;
  DecompositionTableParams& p = table.params;
  p.lmax = lmax;
  p.sigma_count = sigma_count;
  p.aspect_count = aspect_count;
  if (usage < 0 || usage > int32_t(DirectionUsage::kMirrorPairs)) return std::nullopt;
  p.usage = static_cast<DirectionUsage>(usage);
  if (!r.get(p.sigma_min) || !r.get(p.sigma_max) || !r.get(p.aspect_min) || !r.get(table.worst_convergence))
    return std::nullopt;
  if (!(p == expected)) return std::nullopt;
  if (!r.get(hash) || !r.get(direction_count) || !r.get(weight_count)) return std::nullopt;
  const std::vector<Vec3> current_directions = directionsFor(expected.lmax, expected.usage);
  if (hash != directionHash(current_directions) || direction_count != current_directions.size()) return std::nullopt;
  const uint64_t expected_weights = static_cast<uint64_t>(p.sigma_count * p.aspect_count + 1) * (p.lmax + 1) * direction_count;
  if (weight_count != expected_weights) return std::nullopt;
  if (body - r.offset != (direction_count * 3 + weight_count) * sizeof(double)) return std::nullopt;
  table.directions.resize(direction_count);
  for (Vec3& d : table.directions)
    if (!r.get(d.x) || !r.get(d.y) || !r.get(d.z)) return std::nullopt;
  table.weights.resize(weight_count);
  for (double& v : table.weights)
    if (!r.get(v) || !std::isfinite(v)) return std::nullopt;
  return table;
}

}  // namespace isd::sh
