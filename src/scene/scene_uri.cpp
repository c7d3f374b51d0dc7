#include "scene/scene_uri.h"

#include "core/error.h"

namespace isd::scene {
namespace {

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

[[noreturn]] void refuse(const std::string& source, const std::string& what, const std::string& uri,
                         const std::string& why) {
  throw Error(ExitCode::kBadScene,
              "'" + source + "': " + what + " has URI '" + uri + "', which is refused: " + why);
}

}  // namespace

bool isDataUri(const std::string& uri) { return uri.rfind("data:", 0) == 0; }

std::string percentDecode(const std::string& uri) {
  std::string decoded;
  decoded.reserve(uri.size());
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && hexValue(uri[i + 1]) >= 0 && hexValue(uri[i + 2]) >= 0) {
      decoded.push_back(static_cast<char>(hexValue(uri[i + 1]) * 16 + hexValue(uri[i + 2])));
      i += 2;
    } else {
      decoded.push_back(uri[i]);
    }
  }
  return decoded;
}

bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& base_dir) {
  std::error_code error;
  const std::filesystem::path folder = std::filesystem::weakly_canonical(base_dir, error);
  if (error) return false;
  const std::filesystem::path target = std::filesystem::weakly_canonical(path, error);
  if (error) return false;
  // Component-wise prefix test, so "/scenes/a" does not count as inside "/scenes/ab".
  auto target_part = target.begin();
  for (auto folder_part = folder.begin(); folder_part != folder.end(); ++folder_part, ++target_part) {
    if (folder_part->empty()) continue;  // trailing separator
    if (target_part == target.end() || *target_part != *folder_part) return false;
  }
  return true;
}

std::filesystem::path resolveSceneUri(const std::string& uri, const std::filesystem::path& base_dir,
                                      const std::string& source, const std::string& what) {
  const std::string decoded = percentDecode(uri);
  if (decoded.empty()) refuse(source, what, uri, "it is empty");
  if (decoded.find('\0') != std::string::npos) refuse(source, what, uri, "it contains a NUL byte");
  // A ':' before the first '/' is a scheme (http:, file:, ...): not a relative file reference.
  const size_t colon = decoded.find(':');
  if (colon != std::string::npos && colon < decoded.find('/'))
    refuse(source, what, uri, "only data: URIs and relative file paths are allowed");
  const std::filesystem::path relative(decoded);
  if (relative.is_absolute() || decoded[0] == '/' || decoded[0] == '\\')
    refuse(source, what, uri, "absolute paths are not allowed");
  for (const auto& part : relative)
    if (part == "..") refuse(source, what, uri, "'..' may not leave the scene's folder");

  const std::filesystem::path folder = base_dir.empty() ? std::filesystem::path(".") : base_dir;
  const std::filesystem::path target = folder / relative;
  // Symlinks are followed here, so a link inside the folder pointing elsewhere is refused too.
  if (!isInsideFolder(target, folder))
    refuse(source, what, uri, "it resolves outside the scene's folder '" + folder.string() + "'");
  std::error_code error;
  if (!std::filesystem::is_regular_file(target, error))
    throw Error(ExitCode::kFileAccess, "'" + source + "': " + what + " refers to '" +
                                           target.string() + "', which does not exist or is not a file");
  return std::filesystem::weakly_canonical(target, error);
}

}  // namespace isd::scene
