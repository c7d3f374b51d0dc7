#include "scene/gltf_precheck.h"

#include "core/error.h"
#include "scene/scene_limits.h"
#include "scene/scene_uri.h"

namespace isd::scene {
namespace {

using nlohmann::json;

// Extensions that change how geometry or images must be decoded; a file requiring one of these
// cannot be drawn correctly without it, so it is refused.
bool isGeometryOrImageCodec(const std::string& name) {
  return name == "KHR_draco_mesh_compression" || name == "EXT_meshopt_compression" ||
         name == "KHR_mesh_quantization" || name == "KHR_texture_basisu" ||
         name == "EXT_texture_webp" || name == "EXT_texture_avif";
}

// Extensions we can ignore because the renderer only uses geometry, base colour, metallic and
// roughness: texture transforms (ToyCar requires KHR_texture_transform for a fabric's tiling),
// extra material lobes, lights and variants.
bool isIgnorableExtension(const std::string& name) {
  return name == "KHR_texture_transform" || name.rfind("KHR_materials_", 0) == 0 ||
         name == "KHR_lights_punctual";
}

class Checker {
 public:
  Checker(const json& document, const GltfContainer& container, const std::filesystem::path& base_dir,
          const std::string& source)
      : document_(document), container_(container), base_dir_(base_dir), source_(source) {}

  PrecheckResult run() {
    if (!document_.is_object()) fail("the JSON top level is not an object");
    checkVersion();
    checkRequiredExtensions();
    checkBuffers();
    checkBufferViews();
    checkImagesTexturesMaterials();
    return std::move(result_);
  }

 private:
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(ExitCode::kBadScene, "'" + source_ + "': " + why);
  }

  const json& array(const char* key) const {
    static const json kEmpty = json::array();
    if (!document_.contains(key)) return kEmpty;
    if (!document_[key].is_array()) fail(std::string("'") + key + "' is not an array");
    return document_[key];
  }

  // An optional non-negative integer index into an array of `limit` elements; -1 when absent.
  int64_t optionalIndex(const json& object, const char* key, size_t limit, const std::string& what) const {
    if (!object.is_object() || !object.contains(key)) return -1;
    const json& value = object[key];
    if (!value.is_number_integer() || value.get<int64_t>() < 0 ||
        static_cast<uint64_t>(value.get<int64_t>()) >= limit)
      fail(what + " has " + key + " " + value.dump() + ", out of range (there are " +
           std::to_string(limit) + ")");
    return value.get<int64_t>();
  }

  uint64_t unsignedField(const json& object, const char* key, uint64_t fallback, const std::string& what) const {
    if (!object.contains(key)) return fallback;
    const json& value = object[key];
    if (!value.is_number_integer() || value.get<int64_t>() < 0)
      fail(what + " has " + key + " " + value.dump() + ", which is not a non-negative integer");
    return value.get<uint64_t>();
  }

  void checkVersion() const {
    const json* asset = document_.contains("asset") ? &document_["asset"] : nullptr;
    if (!asset || !asset->is_object() || !asset->contains("version") || !(*asset)["version"].is_string())
      fail("it has no asset.version: not a glTF file");
    const std::string version = (*asset)["version"].get<std::string>();
    if (version.rfind("2.", 0) != 0) fail("glTF version '" + version + "' is not supported (only 2.x)");
  }

  void checkRequiredExtensions() {
    for (const json& entry : array("extensionsRequired")) {
      if (!entry.is_string()) fail("extensionsRequired holds a non-string");
      const std::string name = entry.get<std::string>();
      if (isIgnorableExtension(name) && !isGeometryOrImageCodec(name)) {
        result_.warnings.push_back("'" + source_ + "' requires " + name +
                                   ", which isd ignores (it only uses geometry and base colour)");
      } else {
        fail("it requires extension " + name + ", which isd does not support");
      }
    }
  }

  void checkBuffers() {
    const json& buffers = array("buffers");
    for (size_t i = 0; i < buffers.size(); ++i) {
      const std::string what = "buffer " + std::to_string(i);
      const json& buffer = buffers[i];
      if (!buffer.is_object()) fail(what + " is not an object");
      const uint64_t byte_length = unsignedField(buffer, "byteLength", 0, what);
      if (byte_length == 0) fail(what + " has no byteLength (or 0)");
      if (byte_length > kMaxSceneFileBytes)
        fail(what + " declares " + std::to_string(byte_length) + " bytes, beyond the " +
             std::to_string(kMaxSceneFileBytes) + "-byte limit");
      buffer_lengths_.push_back(byte_length);
      if (!buffer.contains("uri")) {
        if (!container_.is_glb || i != 0) fail(what + " has no uri (only a GLB's buffer 0 may omit it)");
        if (byte_length > container_.bin.size())
          fail(what + " declares " + std::to_string(byte_length) + " bytes but the GLB BIN chunk has " +
               std::to_string(container_.bin.size()));
        continue;
      }
      if (!buffer["uri"].is_string()) fail(what + " has a non-string uri");
      checkBufferUri(buffer["uri"].get<std::string>(), byte_length, what);
    }
  }

  void checkBufferUri(const std::string& uri, uint64_t byte_length, const std::string& what) const {
    if (isDataUri(uri)) {
      const size_t comma = uri.find(',');
      if (comma == std::string::npos || uri.rfind(";base64", comma) == std::string::npos)
        fail(what + " has a data: URI that is not base64");
      // Decoded size of the base64 payload, from its length and '=' padding.
      size_t payload = uri.size() - comma - 1;
      size_t padding = 0;
      while (payload > 0 && padding < 2 && uri[comma + payload - padding] == '=') ++padding;
      const uint64_t decoded = payload / 4 * 3 - (payload % 4 == 0 ? padding : 0) +
                               (payload % 4 > 1 ? payload % 4 - 1 : 0);
      if (decoded != byte_length)
        fail(what + " has a data: URI holding " + std::to_string(decoded) +
             " bytes but byteLength says " + std::to_string(byte_length));
      return;
    }
    const std::filesystem::path file = resolveSceneUri(uri, base_dir_, source_, what);
    std::error_code error;
    const uint64_t size = std::filesystem::file_size(file, error);
    if (error) throw Error(ExitCode::kFileAccess, "'" + source_ + "': cannot read " + what + " '" + file.string() + "'");
    if (size != byte_length)
      fail(what + " file '" + file.string() + "' has " + std::to_string(size) +
           " bytes but byteLength says " + std::to_string(byte_length) +
           (size < byte_length ? " (truncated)" : ""));
  }

  void checkBufferViews() {
    const json& views = array("bufferViews");
    for (size_t i = 0; i < views.size(); ++i) {
      const std::string what = "bufferView " + std::to_string(i);
      if (!views[i].is_object()) fail(what + " is not an object");
      if (!views[i].contains("buffer")) fail(what + " has no buffer");
      const int64_t buffer = optionalIndex(views[i], "buffer", buffer_lengths_.size(), what);
      const uint64_t offset = unsignedField(views[i], "byteOffset", 0, what);
      const uint64_t length = unsignedField(views[i], "byteLength", 0, what);
      if (length == 0) fail(what + " has no byteLength (or 0)");
      // Both are below 2^63 as JSON integers, and each is compared before adding.
      const uint64_t limit = buffer_lengths_[static_cast<size_t>(buffer)];
      if (offset > limit || length > limit - offset)
        fail(what + " spans bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
             " of buffer " + std::to_string(buffer) + ", which has only " + std::to_string(limit));
      const uint64_t stride = unsignedField(views[i], "byteStride", 0, what);
      if (views[i].contains("byteStride") && (stride < 4 || stride > 252))
        fail(what + " has byteStride " + std::to_string(stride) + " (glTF allows 4..252)");
    }
    view_count_ = views.size();
  }

  void checkImagesTexturesMaterials() {
    const json& images = array("images");
    const json& textures = array("textures");
    for (size_t i = 0; i < textures.size(); ++i)
      optionalIndex(textures[i], "source", images.size(), "texture " + std::to_string(i));

    for (const json& material : array("materials")) {
      if (!material.is_object() || !material.contains("pbrMetallicRoughness")) continue;
      const json& pbr = material["pbrMetallicRoughness"];
      if (!pbr.is_object() || !pbr.contains("baseColorTexture")) continue;
      const int64_t texture = optionalIndex(pbr["baseColorTexture"], "index", textures.size(),
                                            "a material's baseColorTexture");
      if (texture < 0) fail("a material's baseColorTexture has no index");
      const int64_t image = optionalIndex(textures[static_cast<size_t>(texture)], "source",
                                          images.size(), "texture " + std::to_string(texture));
      if (image >= 0) result_.base_color_images.insert(static_cast<int>(image));
    }

    for (size_t i = 0; i < images.size(); ++i) {
      const std::string what = "image " + std::to_string(i);
      const json& image = images[i];
      if (!image.is_object()) fail(what + " is not an object");
      optionalIndex(image, "bufferView", view_count_, what);
      if (!image.contains("uri")) continue;
      if (!image["uri"].is_string()) fail(what + " has a non-string uri");
      const std::string uri = image["uri"].get<std::string>();
      if (isDataUri(uri)) continue;
      try {
        resolveSceneUri(uri, base_dir_, source_, what);
      } catch (const Error& error) {
        // A missing image the renderer never uses (normal map, occlusion...) is only a warning;
        // a refused URI is always an error.
        if (error.code() != ExitCode::kFileAccess || result_.base_color_images.count(static_cast<int>(i)))
          throw;
        result_.warnings.push_back(error.what());
      }
    }
  }

  const json& document_;
  const GltfContainer& container_;
  const std::filesystem::path& base_dir_;
  const std::string& source_;
  PrecheckResult result_;
  std::vector<uint64_t> buffer_lengths_;
  size_t view_count_ = 0;
};

}  // namespace

PrecheckResult precheckGltf(const json& document, const GltfContainer& container,
                            const std::filesystem::path& base_dir, const std::string& source) {
  return Checker(document, container, base_dir, source).run();
}

}  // namespace isd::scene
