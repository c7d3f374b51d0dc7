#include "io/exr_codec.h"

#include <algorithm>
#include <cstring>
#include <exception>
#include <mutex>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfIO.h>
#include <OpenEXR/ImfInputFile.h>
#include <OpenEXR/ImfOutputFile.h>
#include <OpenEXR/IexBaseExc.h>

#include "core/error.h"
#include "io/envmap_io.h"
#include "io/exr_header_check.h"

namespace isd::io {
namespace {

constexpr uint8_t kExrMagic[4] = {0x76, 0x2f, 0x31, 0x01};

// OpenEXR reads through this so the file is opened and size-checked once, by readFileBytes.
class MemoryInputStream : public Imf::IStream {
 public:
  MemoryInputStream(std::span<const uint8_t> bytes, const std::string& name)
      : Imf::IStream(name.c_str()), bytes_(bytes) {}

  bool read(char destination[], int count) override {
    if (count < 0 || static_cast<uint64_t>(count) > bytes_.size() - position_)
      throw Iex::InputExc("unexpected end of file");
    std::memcpy(destination, bytes_.data() + position_, static_cast<size_t>(count));
    position_ += static_cast<uint64_t>(count);
    return position_ < bytes_.size();
  }
  uint64_t tellg() override { return position_; }
  void seekg(uint64_t position) override {
    if (position > bytes_.size()) throw Iex::InputExc("seek past the end of file");
    position_ = position;
  }

 private:
  std::span<const uint8_t> bytes_;
  uint64_t position_ = 0;
};

// OpenEXR sizes its line and tile buffers from the header; capping the sizes it accepts makes a
// header claiming 2^31 columns fail in the header check instead of in a huge allocation.
void limitOpenExrSizes() {
  static std::once_flag once;
  std::call_once(once, [] {
    Imf::Header::setMaxImageSize(kMaxEnvmapSide, kMaxEnvmapSide);
    Imf::Header::setMaxTileSize(kMaxEnvmapSide, kMaxEnvmapSide);
  });
}

[[noreturn]] void badExr(const std::string& source, const std::string& why) {
  throw Error(ExitCode::kBadEnvmap, "'" + source + "' is not a readable OpenEXR image: " + why);
}

ImageRGB decodeValidatedExr(std::span<const uint8_t> bytes, const std::string& source) {
  MemoryInputStream stream(bytes, source);
  Imf::InputFile file(stream);
  const Imath::Box2i window = file.header().dataWindow();
  const int64_t width = int64_t{window.max.x} - window.min.x + 1;
  const int64_t height = int64_t{window.max.y} - window.min.y + 1;
  checkEnvmapSize(width, height, source);
  // OpenEXR knows from the chunk offset table whether every chunk is present; checking it before
  // the image is allocated stops a short (truncated or forged) file from claiming a size it does
  // not hold and making us allocate up to the 1.5 GiB limit for nothing (found by fuzz_exr).
  if (!file.isComplete()) badExr(source, "the file is incomplete (truncated)");

  const Imf::ChannelList& channels = file.header().channels();
  const char* const rgb_names[3] = {"R", "G", "B"};
  bool has_rgb = false;
  for (const char* name : rgb_names) has_rgb |= channels.findChannel(name) != nullptr;
  const bool grey = !has_rgb && channels.findChannel("Y") != nullptr;
  if (!has_rgb && !grey) badExr(source, "it has no R, G, B or Y channel");
  for (const char* name : {"R", "G", "B", "Y"}) {
    const Imf::Channel* channel = channels.findChannel(name);
    if (channel && (channel->xSampling != 1 || channel->ySampling != 1))
      badExr(source, std::string("channel ") + name + " is subsampled, which is not supported");
  }

  ImageRGB image(static_cast<int>(width), static_cast<int>(height));
  constexpr size_t kPixelStride = 3 * sizeof(float);
  const size_t row_stride = kPixelStride * static_cast<size_t>(width);
  Imf::FrameBuffer frame;
  // Channels the file lacks are filled with 0 by OpenEXR (the Slice fill value).
  for (int c = 0; c < (grey ? 1 : 3); ++c) {
    frame.insert(grey ? "Y" : rgb_names[c],
                 Imf::Slice::Make(Imf::FLOAT, image.texels.data() + c, window, kPixelStride,
                                  row_stride, 1, 1, 0.0));
  }
  file.setFrameBuffer(frame);
  file.readPixels(window.min.y, window.max.y);
  if (!file.isComplete()) badExr(source, "the file is incomplete (truncated)");

  if (grey) {
    for (size_t i = 0; i < image.texels.size(); i += 3)
      image.texels[i + 1] = image.texels[i + 2] = image.texels[i];
  }
  return image;
}

}  // namespace

bool hasExrMagic(std::span<const uint8_t> bytes) {
  return bytes.size() >= 4 && std::equal(kExrMagic, kExrMagic + 4, bytes.begin());
}

ImageRGB decodeExr(std::span<const uint8_t> bytes, const std::string& source) {
  if (!hasExrMagic(bytes)) badExr(source, "it does not start with the OpenEXR magic number");
  limitOpenExrSizes();
  checkExrHeaderFits(bytes, source);
  try {
    return decodeValidatedExr(bytes, source);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& failure) {
    // OpenEXR reports corrupt, truncated or unsupported data (and failed allocations) this way.
    badExr(source, failure.what());
  }
}

void encodeExrFile(const std::filesystem::path& path, const ImageRGB& image) {
  try {
    Imf::Header header(image.width, image.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* name : {"R", "G", "B"}) header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    Imf::OutputFile file(path.c_str(), header);
    constexpr size_t kPixelStride = 3 * sizeof(float);
    const size_t row_stride = kPixelStride * static_cast<size_t>(image.width);
    // OpenEXR's Slice takes a non-const pointer even for writing; it only reads through it.
    char* base = reinterpret_cast<char*>(const_cast<float*>(image.texels.data()));
    Imf::FrameBuffer frame;
    frame.insert("R", Imf::Slice(Imf::FLOAT, base + 0 * sizeof(float), kPixelStride, row_stride));
    frame.insert("G", Imf::Slice(Imf::FLOAT, base + 1 * sizeof(float), kPixelStride, row_stride));
    frame.insert("B", Imf::Slice(Imf::FLOAT, base + 2 * sizeof(float), kPixelStride, row_stride));
    file.setFrameBuffer(frame);
    file.writePixels(image.height);
  } catch (const std::exception& failure) {
    throw Error(ExitCode::kFileAccess,
                "cannot write OpenEXR file '" + path.string() + "': " + failure.what());
  }
}

}  // namespace isd::io
