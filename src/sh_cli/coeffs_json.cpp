#include "sh_cli/coeffs_json.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "core/error.h"
#include "io/atomic_file.h"
#include "io/file_bytes.h"

namespace isd::sh_cli {
namespace {

using nlohmann::json;

// 64 MiB: an L = 1000 file is ~60 MB of text; anything bigger is not an SH file.
constexpr uint64_t kMaxFileBytes = 64ull << 20;

[[noreturn]] void bad(const std::string& source, const std::string& what) {
  throw isd::Error(isd::ExitCode::kBadEnvmap, source + ": " + what);
}

}  // namespace

const char* const kConventionTag =
    "real orthonormal SH, no Condon-Shortley phase, index l(l+1)+k, k<0 sin(|k|phi), k>0 cos(k phi), "
    "SH frame s = (-d.z, -d.x, d.y) of world d";

std::string coefficientsToJson(const sh::ShCoefficientsRGB& coefficients) {
  sh::validateCoefficients(coefficients, "SH coefficients to write");
  // One [r, g, b] triple per line (in index order) keeps the file readable and diffable; values
  // are written with round-trip precision by nlohmann::json.
  std::string text = "{\n \"lmax\": " + std::to_string(coefficients.lmax) + ",\n \"window\": " +
                     json(sh::windowName(coefficients.window)).dump() + ",\n \"convention\": " +
                     json(kConventionTag).dump() + ",\n \"coefficients\": [\n";
  for (size_t i = 0; i < coefficients.rgb.size(); ++i) {
    const auto& rgb = coefficients.rgb[i];
    text += "  " + json::array({rgb[0], rgb[1], rgb[2]}).dump() + (i + 1 < coefficients.rgb.size() ? ",\n" : "\n");
  }
  return text + " ]\n}\n";
}

sh::ShCoefficientsRGB coefficientsFromJson(const std::string& text, const std::string& source) {
  json document;
  try {
    document = json::parse(text);  // rejects NaN/Infinity literals: they are not JSON
  } catch (const json::exception& error) {  // parse errors, and numbers beyond double range
    bad(source, std::string("not valid JSON (") + error.what() + ")");
  }
  if (!document.is_object()) bad(source, "top level is not a JSON object");
  for (const char* key : {"lmax", "window", "convention", "coefficients"})
    if (!document.contains(key)) bad(source, std::string("missing key \"") + key + "\"");
  if (!document["lmax"].is_number_integer()) bad(source, "\"lmax\" is not an integer");
  const long long lmax = document["lmax"].get<long long>();
  if (lmax < 0 || lmax > sh::kMaxDegree)
    bad(source, "\"lmax\" " + std::to_string(lmax) + " outside [0, " + std::to_string(sh::kMaxDegree) + "]");
  if (!document["window"].is_string()) bad(source, "\"window\" is not a string");
  sh::Window window;
  try {
    window = sh::parseWindow(document["window"].get<std::string>());
  } catch (const isd::Error& error) {
    bad(source, error.what());
  }
  if (!document["convention"].is_string() || document["convention"].get<std::string>() != kConventionTag)
    bad(source, std::string("\"convention\" is not \"") + kConventionTag + "\"");
  const json& list = document["coefficients"];
  if (!list.is_array()) bad(source, "\"coefficients\" is not a list");
  const size_t expected = static_cast<size_t>(sh::shCount(static_cast<int>(lmax)));
  if (list.size() != expected)
    bad(source, "\"coefficients\" has " + std::to_string(list.size()) + " entries, lmax " +
                    std::to_string(lmax) + " needs " + std::to_string(expected));
  sh::ShCoefficientsRGB coefficients(static_cast<int>(lmax), window);
  for (size_t i = 0; i < expected; ++i) {
    const json& entry = list[i];
    if (!entry.is_array() || entry.size() != 3)
      bad(source, "coefficient " + std::to_string(i) + " is not an [r, g, b] triple");
    for (int c = 0; c < 3; ++c) {
      if (!entry[c].is_number()) bad(source, "coefficient " + std::to_string(i) + " has a non-number");
      const double value = entry[c].get<double>();
      if (!std::isfinite(value)) bad(source, "coefficient " + std::to_string(i) + " is not finite");
      coefficients.rgb[i][c] = value;
    }
  }
  return coefficients;
}

void writeCoefficientsFile(const std::filesystem::path& path, const sh::ShCoefficientsRGB& coefficients) {
  const std::string text = coefficientsToJson(coefficients);
  io::writeFileAtomically(path, [&](const std::filesystem::path& temp_path) {
    std::ofstream file(temp_path, std::ios::binary);
    file << text;
    file.close();
    if (!file) throw isd::Error(isd::ExitCode::kFileAccess, "cannot write " + path.string());
  });
}

sh::ShCoefficientsRGB readCoefficientsFile(const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = io::readFileBytes(path, kMaxFileBytes, isd::ExitCode::kBadEnvmap);
  return coefficientsFromJson(std::string(bytes.begin(), bytes.end()), path.string());
}

}  // namespace isd::sh_cli
