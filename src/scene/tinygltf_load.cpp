// The one translation unit that compiles tinygltf. stb_image's implementation comes from isd_io
// (src/io/stb_impl.cpp), so only TINYGLTF_IMPLEMENTATION is defined here.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wsign-compare"
#endif
#define TINYGLTF_IMPLEMENTATION
#include "scene/tinygltf_load.h"
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#include <stb_image.h>

#include "core/error.h"
#include "io/file_bytes.h"
#include "scene/scene_limits.h"
#include "scene/scene_uri.h"

namespace isd::scene {
namespace {

struct LoadContext {
  std::filesystem::path base_dir;
  std::string source;
  const std::set<int>* wanted_images = nullptr;
  std::map<int, Texture>* decoded_images = nullptr;
  std::string failure;  // our own message, preferred over tinygltf's when set
};

bool fileExistsInside(const std::string& path, void* user_data) {
  const auto* context = static_cast<const LoadContext*>(user_data);
  std::error_code error;
  return std::filesystem::is_regular_file(path, error) && isInsideFolder(path, context->base_dir);
}

std::string expandNothing(const std::string& path, void*) { return path; }

bool readInside(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* user_data) {
  auto* context = static_cast<LoadContext*>(user_data);
  if (!isInsideFolder(path, context->base_dir)) {
    context->failure = "'" + context->source + "': refusing to read '" + path + "' outside the scene's folder";
    *err = context->failure;
    return false;
  }
  try {
    *out = io::readFileBytes(path, kMaxSceneFileBytes, ExitCode::kBadScene);
    return true;
  } catch (const Error& error) {
    context->failure = "'" + context->source + "': " + error.what();
    *err = context->failure;
    return false;
  }
}

bool writeNothing(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  *err = "isd never writes through tinygltf";
  return false;
}

bool decodeBaseColorImage(tinygltf::Image* image, const int image_index, std::string* err, std::string*,
                          int, int, const unsigned char* bytes, int size, void* user_data) {
  auto* context = static_cast<LoadContext*>(user_data);
  if (!context->wanted_images->count(image_index)) return true;  // never drawn: not decoded
  const std::string what = "image " + std::to_string(image_index) +
                           (image->uri.empty() ? "" : " ('" + image->uri + "')") +
                           (image->name.empty() ? "" : " named '" + image->name + "'");
  auto fail = [&](const std::string& why) {
    context->failure = "'" + context->source + "': base colour " + what + " " + why;
    *err = context->failure;
    return false;
  };
  int width = 0, height = 0, channels = 0;
  if (size <= 0 || !stbi_info_from_memory(bytes, size, &width, &height, &channels))
    return fail(std::string("cannot be decoded: ") + (stbi_failure_reason() ? stbi_failure_reason() : "unknown format"));
  if (width <= 0 || height <= 0 || width > kMaxTextureSide || height > kMaxTextureSide ||
      static_cast<uint64_t>(width) * static_cast<uint64_t>(height) > kMaxTexturePixels)
    return fail("has an absurd size " + std::to_string(width) + " x " + std::to_string(height));
  stbi_uc* pixels = stbi_load_from_memory(bytes, size, &width, &height, &channels, 4);
  if (!pixels)
    return fail(std::string("cannot be decoded: ") + (stbi_failure_reason() ? stbi_failure_reason() : "corrupt data"));
  Texture texture;
  texture.width = width;
  texture.height = height;
  texture.rgba8.assign(pixels, pixels + static_cast<size_t>(width) * height * 4);
  stbi_image_free(pixels);
  (*context->decoded_images)[image_index] = std::move(texture);
  return true;
}

}  // namespace

TinygltfResult loadWithTinygltf(const GltfContainer& container, const std::filesystem::path& base_dir,
                                const std::string& source, const std::set<int>& base_color_images) {
  TinygltfResult result;
  LoadContext context;
  context.base_dir = base_dir.empty() ? std::filesystem::path(".") : base_dir;
  context.source = source;
  context.wanted_images = &base_color_images;
  context.decoded_images = &result.decoded_images;

  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({fileExistsInside, expandNothing, readInside, writeNothing, &context});
  loader.SetImageLoader(decodeBaseColorImage, &context);

  std::string error, warning;
  bool loaded = false;
  try {
    const std::string base = context.base_dir.string();
    if (container.is_glb) {
      loaded = loader.LoadBinaryFromMemory(&result.model, &error, &warning, container.glb.data(),
                                           static_cast<unsigned>(container.glb.size()), base);
    } else {
      loaded = loader.LoadASCIIFromString(&result.model, &error, &warning, container.json.data(),
                                          static_cast<unsigned>(container.json.size()), base);
    }
  } catch (const std::exception& failure) {
    // tinygltf's JSON access can throw on values of unexpected types.
    throw Error(ExitCode::kBadScene, "'" + source + "': malformed glTF: " + failure.what());
  }
  if (!context.failure.empty()) throw Error(ExitCode::kBadScene, context.failure);
  if (!loaded) {
    while (!error.empty() && (error.back() == '\n' || error.back() == ' ')) error.pop_back();
    throw Error(ExitCode::kBadScene, "'" + source + "': malformed glTF: " + error);
  }
  size_t line_start = 0;
  while (line_start < warning.size()) {
    const size_t line_end = std::min(warning.find('\n', line_start), warning.size());
    if (line_end > line_start)
      result.warnings.push_back("'" + source + "': " + warning.substr(line_start, line_end - line_start));
    line_start = line_end + 1;
  }
  for (int image : base_color_images)
    if (!result.decoded_images.count(image))
      throw Error(ExitCode::kBadScene, "'" + source + "': base colour image " + std::to_string(image) +
                                           " could not be read");
  return result;
}

}  // namespace isd::scene
