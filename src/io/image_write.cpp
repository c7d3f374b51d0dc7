#include "io/image_write.h"

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <stb_image_write.h>

#include "core/error.h"
#include "core/tonemap.h"
#include "io/atomic_file.h"
#include "io/envmap_io.h"
#include "io/exr_codec.h"
#include "io/file_bytes.h"

namespace isd::io {
namespace {

void checkImage(const ImageRGB& image, const std::filesystem::path& path) {
  if (image.empty() || image.texels.size() != static_cast<size_t>(image.width) * image.height * 3)
    throw Error(ExitCode::kInternal, "refusing to write '" + path.string() + "': the image is " +
                                         std::to_string(image.width) + " x " +
                                         std::to_string(image.height) + " with " +
                                         std::to_string(image.texels.size()) + " values");
}

void appendBytes(void* context, void* data, int size) {
  auto* buffer = static_cast<std::vector<uint8_t>*>(context);
  const auto* bytes = static_cast<const uint8_t*>(data);
  buffer->insert(buffer->end(), bytes, bytes + size);
}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

void writeBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "wb"));
  if (!file) throw Error(ExitCode::kFileAccess, "cannot create '" + path.string() + "'");
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file.get()) == bytes.size();
  // fclose flushes; a full disk shows up here, so its result counts too.
  if (!written || std::fclose(file.release()) != 0)
    throw Error(ExitCode::kFileAccess, "cannot write all of '" + path.string() + "'");
}

}  // namespace

void writeExr(const std::filesystem::path& path, const ImageRGB& image) {
  checkImage(image, path);
  writeFileAtomically(path, [&](const std::filesystem::path& temp_path) {
    encodeExrFile(temp_path, image);
  });
}

void writePng(const std::filesystem::path& path, const ImageRGB& image, float exposure) {
  checkImage(image, path);
  writePngSrgb8(path, image.width, image.height, tonemapToSrgb8(image, exposure));
}

void writePngSrgb8(const std::filesystem::path& path, int width, int height, const std::vector<uint8_t>& rgb) {
  if (width <= 0 || height <= 0 || rgb.size() != static_cast<size_t>(width) * height * 3)
    throw Error(ExitCode::kInternal, "refusing to write '" + path.string() + "': " + std::to_string(rgb.size()) +
                                         " bytes for " + std::to_string(width) + " x " + std::to_string(height));
  std::vector<uint8_t> png;
  if (!stbi_write_png_to_func(appendBytes, &png, width, height, 3, rgb.data(), width * 3))
    throw Error(ExitCode::kFileAccess, "cannot encode PNG for '" + path.string() + "'");
  writeFileAtomically(path, [&](const std::filesystem::path& temp_path) {
    writeBytes(temp_path, png);
  });
}

ImageRGB readExr(const std::filesystem::path& path) {
  const std::vector<uint8_t> bytes = readFileBytes(path, kMaxEnvmapFileBytes, ExitCode::kBadEnvmap);
  return decodeExr(bytes, path.string());
}

}  // namespace isd::io
