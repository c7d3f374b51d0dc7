// Where a glTF URI may point. Only data: URIs and relative paths that stay inside the scene's
// folder are allowed: absolute paths, any scheme (http:, file:, ...), '..' escapes and symlinks
// that resolve outside the folder are refused with kBadScene. This is the single rule used both
// when checking the JSON before loading and in the file callbacks given to tinygltf.
#pragma once

#include <filesystem>
#include <string>

namespace isd::scene {

bool isDataUri(const std::string& uri);

// RFC 3986 percent-decoding, as tinygltf applies it before opening a file.
std::string percentDecode(const std::string& uri);

// The canonical path of the file `uri` names inside `base_dir`. Throws isd::Error(kBadScene)
// naming `source` and `what` (e.g. "buffer 0") when the URI is refused, and kFileAccess when the
// file it names does not exist.
std::filesystem::path resolveSceneUri(const std::string& uri, const std::filesystem::path& base_dir,
                                      const std::string& source, const std::string& what);

// True when `path` (made canonical) lies inside canonical `base_dir`.
bool isInsideFolder(const std::filesystem::path& path, const std::filesystem::path& base_dir);

}  // namespace isd::scene
