#include "render/derived_cache.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "core/cache_dir.h"
#include "io/atomic_file.h"
#include "sh/decomposition_table.h"
#include "sh/sh_projection.h"

namespace isd::render {
namespace {

constexpr char kMagic[8] = {'I', 'S', 'D', 'C', 'A', 'C', 'H', 'E'};
constexpr uint32_t kFormatVersion = 1;

// Header: magic, version, kind length + kind, payload size, payload checksum.
struct Writer {
  std::vector<uint8_t> bytes;
  template <typename T>
  void put(const T& value) {
    const auto* p = reinterpret_cast<const uint8_t*>(&value);
    bytes.insert(bytes.end(), p, p + sizeof(T));
  }
  template <typename T>
  void putArray(const std::vector<T>& values) {
    put<uint64_t>(values.size());
    const auto* p = reinterpret_cast<const uint8_t*>(values.data());
    bytes.insert(bytes.end(), p, p + values.size() * sizeof(T));
  }
};

struct Reader {
  const std::vector<uint8_t>& bytes;
  size_t at = 0;
  bool ok = true;
  template <typename T>
  T get() {
    T value{};
    if (at + sizeof(T) > bytes.size()) {
      ok = false;
      return value;
    }
    std::memcpy(&value, bytes.data() + at, sizeof(T));
    at += sizeof(T);
    return value;
  }
  template <typename T>
  std::vector<T> getArray() {
    const uint64_t n = get<uint64_t>();
    if (!ok || n > (bytes.size() - at) / sizeof(T)) {
      ok = false;
      return {};
    }
    std::vector<T> values(n);
    std::memcpy(values.data(), bytes.data() + at, n * sizeof(T));
    at += n * sizeof(T);
    return values;
  }
  bool finished() const { return ok && at == bytes.size(); }
};

double msSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

std::string hex(uint64_t value) {
  char text[17];
  std::snprintf(text, sizeof(text), "%016llx", static_cast<unsigned long long>(value));
  return text;
}

// Looks `name` up; on a miss runs `build`, stores `encode(result)` and reports either way.
template <typename T, typename Build, typename Encode, typename Decode>
T throughCache(const std::string& name, const std::string& kind, Build build, Encode encode, Decode decode,
               CacheReport* report) {
  auto start = std::chrono::steady_clock::now();
  const std::filesystem::path path = cacheDirectory() / name;
  CacheReport local;
  std::optional<T> value;
  if (auto payload = readCacheBlob(path, kind)) value = decode(*payload);
  if (value) {
    local.reused = true;
    local.text = "reused " + path.string();
  } else {
    const bool stale = std::filesystem::exists(path);
    value = build();
    local.text = std::string(stale ? "cache was corrupt or stale; rebuilt" : "built") +
                 (writeCacheBlob(path, kind, encode(*value)) ? " (cached to " + path.string() + ")"
                                                             : " (could not write the cache " + path.string() + ")");
  }
  local.ms = msSince(start);
  if (report) *report = local;
  return std::move(*value);
}

}  // namespace

uint64_t envmapKey(const ImageRGB& envmap) {
  const int32_t size[2] = {envmap.width, envmap.height};
  uint64_t hash = sh::fnv1a64(size, sizeof(size));
  return sh::fnv1a64(envmap.texels.data(), envmap.texels.size() * sizeof(float), hash);
}

bool writeCacheBlob(const std::filesystem::path& path, const std::string& kind, const std::vector<uint8_t>& payload) {
  Writer w;
  for (char c : kMagic) w.put(c);
  w.put(kFormatVersion);
  w.put<uint32_t>(static_cast<uint32_t>(kind.size()));
  w.bytes.insert(w.bytes.end(), kind.begin(), kind.end());
  w.put<uint64_t>(payload.size());
  w.put<uint64_t>(sh::fnv1a64(payload.data(), payload.size()));
  w.bytes.insert(w.bytes.end(), payload.begin(), payload.end());
  return io::writeBytesAtomically(path, w.bytes);
}

std::optional<std::vector<uint8_t>> readCacheBlob(const std::filesystem::path& path, const std::string& kind) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  Reader r{bytes};
  for (char c : kMagic)
    if (r.get<char>() != c) return std::nullopt;
  if (r.get<uint32_t>() != kFormatVersion) return std::nullopt;
  const uint32_t kind_size = r.get<uint32_t>();
  if (!r.ok || kind_size != kind.size() || r.at + kind_size > bytes.size() ||
      std::memcmp(bytes.data() + r.at, kind.data(), kind_size) != 0)
    return std::nullopt;
  r.at += kind_size;
  const uint64_t size = r.get<uint64_t>(), checksum = r.get<uint64_t>();
  if (!r.ok || size != bytes.size() - r.at) return std::nullopt;
  std::vector<uint8_t> payload(bytes.begin() + static_cast<std::ptrdiff_t>(r.at), bytes.end());
  if (sh::fnv1a64(payload.data(), payload.size()) != checksum) return std::nullopt;
  return payload;
}

BandLimitedEnv cachedBandLimitedEnv(const ImageRGB& envmap, uint64_t key, int lmax, sh::Window window,
                                    CacheReport* report) {
  const std::string name = "env_" + hex(key) + "_L" + std::to_string(lmax) + "_" + sh::windowName(window) + ".bin";
  auto encode = [](const BandLimitedEnv& env) {
    Writer w;
    w.put<int32_t>(env.coefficients.lmax);
    std::vector<double> flat;
    for (const auto& c : env.coefficients.rgb) flat.insert(flat.end(), c.begin(), c.end());
    w.putArray(flat);
    w.put<int32_t>(env.image.width);
    w.put<int32_t>(env.image.height);
    w.putArray(env.image.texels);
    return w.bytes;
  };
  auto decode = [&](const std::vector<uint8_t>& bytes) -> std::optional<BandLimitedEnv> {
    Reader r{bytes};
    BandLimitedEnv env;
    const int32_t stored_lmax = r.get<int32_t>();
    std::vector<double> flat = r.getArray<double>();
    const int32_t width = r.get<int32_t>(), height = r.get<int32_t>();
    std::vector<float> texels = r.getArray<float>();
    if (!r.finished() || stored_lmax != lmax || flat.size() != 3 * static_cast<size_t>(sh::shCount(lmax)) ||
        width <= 0 || height <= 0 || texels.size() != 3 * static_cast<size_t>(width) * height)
      return std::nullopt;
    env.coefficients = sh::ShCoefficientsRGB(lmax, window);
    for (size_t i = 0; i < env.coefficients.rgb.size(); ++i)
      env.coefficients.rgb[i] = {flat[3 * i], flat[3 * i + 1], flat[3 * i + 2]};
    env.image = ImageRGB(width, height);
    env.image.texels = std::move(texels);
    return env;
  };
  return throughCache<BandLimitedEnv>(name, "band-limited-env", [&] { return makeBandLimitedEnv(envmap, lmax, window); },
                                      encode, decode, report);
}

EnvSpectrum cachedSpectrum(const ImageRGB& envmap, uint64_t key, int lmax, CacheReport* report) {
  const std::string name = "spectrum_tonemapped_" + hex(key) + "_L" + std::to_string(lmax) + ".bin";
  auto build = [&] {
    const double luma[3] = {0.2126, 0.7152, 0.0722};
    ImageRGB display = envmap;  // 1 - exp(-E): the fixed tonemap's compression, before sRGB
    for (float& t : display.texels) t = 1.0f - std::exp(-t);
    const sh::ShCoefficientsRGB c = sh::projectEquirect(display, lmax);
    EnvSpectrum spectrum;
    spectrum.band_energy.assign(lmax + 1, 0.0);
    for (int l = 0; l <= lmax; ++l)
      for (int k = -l; k <= l; ++k) {
        const auto& e = c.rgb[sh::shIndex(l, k)];
        const double y = luma[0] * e[0] + luma[1] * e[1] + luma[2] * e[2];
        spectrum.band_energy[l] += y * y;
      }
    // Parseval: the integral of E^2 is the sum over all bands; by texel solid angle here.
    for (int i = 0; i < envmap.height; ++i) {
      const double top = M_PI * i / envmap.height, bottom = M_PI * (i + 1) / envmap.height;
      const double solid_angle = (std::cos(top) - std::cos(bottom)) * 2.0 * M_PI / envmap.width;
      for (int j = 0; j < envmap.width; ++j) {
        const float* t = display.at(j, i);
        const double y = luma[0] * t[0] + luma[1] * t[1] + luma[2] * t[2];
        spectrum.total_energy += y * y * solid_angle;
      }
    }
    return spectrum;
  };
  auto encode = [](const EnvSpectrum& s) {
    Writer w;
    w.putArray(s.band_energy);
    w.put(s.total_energy);
    return w.bytes;
  };
  auto decode = [&](const std::vector<uint8_t>& bytes) -> std::optional<EnvSpectrum> {
    Reader r{bytes};
    EnvSpectrum s;
    s.band_energy = r.getArray<double>();
    s.total_energy = r.get<double>();
    if (!r.finished() || s.band_energy.size() != static_cast<size_t>(lmax + 1)) return std::nullopt;
    return s;
  };
  return throughCache<EnvSpectrum>(name, "spectrum", build, encode, decode, report);
}

ImageRGB cachedImage(uint64_t key, const std::string& what, const std::function<ImageRGB()>& build,
                     CacheReport* report) {
  const std::string name = "image_" + hex(key) + "_" + what + ".bin";
  auto encode = [](const ImageRGB& image) {
    Writer w;
    w.put<int32_t>(image.width);
    w.put<int32_t>(image.height);
    w.putArray(image.texels);
    return w.bytes;
  };
  auto decode = [](const std::vector<uint8_t>& bytes) -> std::optional<ImageRGB> {
    Reader r{bytes};
    const int32_t width = r.get<int32_t>(), height = r.get<int32_t>();
    std::vector<float> texels = r.getArray<float>();
    if (!r.finished() || width <= 0 || height <= 0 || texels.size() != 3 * static_cast<size_t>(width) * height)
      return std::nullopt;
    ImageRGB image(width, height);
    image.texels = std::move(texels);
    return image;
  };
  return throughCache<ImageRGB>(name, "image", build, encode, decode, report);
}

CubeFaces cachedCube(uint64_t key, const std::string& what, int size,
                     const std::function<glm::vec3(glm::vec3)>& radiance, CacheReport* report) {
  const std::string name = "cube_" + hex(key) + "_" + what + "_" + std::to_string(size) + ".bin";
  auto encode = [](const CubeFaces& faces) {
    Writer w;
    w.put<int32_t>(faces.size);
    w.put<uint64_t>(faces.levels.size());
    for (const auto& level : faces.levels) w.putArray(level);
    return w.bytes;
  };
  auto decode = [&](const std::vector<uint8_t>& bytes) -> std::optional<CubeFaces> {
    Reader r{bytes};
    CubeFaces faces;
    faces.size = r.get<int32_t>();
    const uint64_t levels = r.get<uint64_t>();
    if (!r.ok || faces.size != size || levels > 32) return std::nullopt;
    for (uint64_t i = 0; i < levels && r.ok; ++i) faces.levels.push_back(r.getArray<float>());
    if (!r.finished() || faces.levels.empty()) return std::nullopt;
    return faces;
  };
  return throughCache<CubeFaces>(name, "cube", [&] { return bakeCube(size, radiance); }, encode, decode, report);
}

}  // namespace isd::render
