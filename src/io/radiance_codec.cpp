// A Radiance RGBE reader of our own (rather than stb_image's) so that every malformed case, a
// truncated file included, is an error instead of silently decoded zeros, and so the size limit
// is checked from the header before the image is allocated.
#include "io/radiance_codec.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <string_view>

#include "core/error.h"
#include "io/envmap_io.h"

namespace isd::io {
namespace {

// A header longer than this is not a Radiance header (real ones are a few hundred bytes).
constexpr size_t kMaxHeaderBytes = 64 * 1024;

[[noreturn]] void badHdr(const std::string& source, const std::string& why) {
  throw Error(ExitCode::kBadEnvmap, "'" + source + "' is not a readable Radiance .hdr image: " + why);
}

class ByteReader {
 public:
  ByteReader(std::span<const uint8_t> bytes, const std::string& source)
      : bytes_(bytes), source_(source) {}

  // One header line without its '\n'; fails when no '\n' comes within the header limit.
  std::string_view line() {
    const size_t start = position_;
    while (position_ < bytes_.size() && bytes_[position_] != '\n') {
      if (position_ >= kMaxHeaderBytes) badHdr(source_, "the header has no end");
      ++position_;
    }
    if (position_ >= bytes_.size()) badHdr(source_, "the file ends inside the header");
    ++position_;
    return {reinterpret_cast<const char*>(bytes_.data()) + start, position_ - 1 - start};
  }
  uint8_t byte() {
    if (position_ >= bytes_.size()) badHdr(source_, "the pixel data is truncated");
    return bytes_[position_++];
  }
  bool nextTwoBytesAre(uint8_t a, uint8_t b) const {  // and 4 bytes remain (an RLE marker)
    return bytes_.size() - position_ >= 4 && bytes_[position_] == a && bytes_[position_ + 1] == b;
  }
  uint8_t peek(size_t offset) const { return bytes_[position_ + offset]; }
  size_t remaining() const { return bytes_.size() - position_; }

 private:
  std::span<const uint8_t> bytes_;
  const std::string& source_;
  size_t position_ = 0;
};

struct Resolution {
  int64_t width = 0;
  int64_t height = 0;
};

// Only "-Y H +X W" (rows from the top, columns left to right) is accepted: every lat-long map in
// use is stored this way, and other orders would silently rotate or mirror the environment.
Resolution parseResolution(std::string_view text, const std::string& source) {
  const std::string line(text);
  const char* cursor = line.c_str();
  auto expect = [&](const char* token) {
    while (*cursor == ' ') ++cursor;
    const std::string_view wanted(token);
    if (std::string_view(cursor).substr(0, wanted.size()) != wanted)
      badHdr(source, "unsupported resolution line '" + line + "' (expected '-Y <height> +X <width>')");
    cursor += wanted.size();
  };
  auto number = [&]() -> int64_t {
    char* end = nullptr;
    errno = 0;
    const long long value = std::strtoll(cursor, &end, 10);
    if (end == cursor || errno != 0) badHdr(source, "bad number in resolution line '" + line + "'");
    cursor = end;
    return value;
  };
  Resolution resolution;
  expect("-Y");
  resolution.height = number();
  expect("+X");
  resolution.width = number();
  while (*cursor == ' ' || *cursor == '\r') ++cursor;
  if (*cursor != '\0') badHdr(source, "trailing text in resolution line '" + line + "'");
  return resolution;
}

void readHeader(ByteReader& reader, const std::string& source) {
  const std::string_view first = reader.line();
  if (first.substr(0, 2) != "#?") badHdr(source, "it does not start with '#?RADIANCE'");
  // Variable lines until the blank line; comments and repeated "#?RADIANCE" lines are ignored.
  for (;;) {
    std::string_view line = reader.line();
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) return;
    if (line.substr(0, 7) == "FORMAT=" && line != "FORMAT=32-bit_rle_rgbe")
      badHdr(source, "unsupported pixel format '" + std::string(line.substr(7)) +
                         "' (only 32-bit_rle_rgbe is read)");
  }
}

// One scanline into 4 bytes per pixel (R, G, B, shared exponent).
void readScanline(ByteReader& reader, int width, std::vector<uint8_t>& rgbe,
                  const std::string& source, int row) {
  auto corrupt = [&]() { badHdr(source, "corrupt run-length data in row " + std::to_string(row)); };
  const bool run_length_encoded = width >= 8 && width < 32768 && reader.nextTwoBytesAre(2, 2) &&
                                  (reader.peek(2) & 0x80) == 0;
  if (!run_length_encoded) {
    for (size_t i = 0; i < rgbe.size(); ++i) rgbe[i] = reader.byte();
    return;
  }
  // The marker's bytes 2-3 repeat the width (big-endian); a mismatch means corrupt data.
  const int marker_width = (reader.peek(2) << 8) | reader.peek(3);
  if (marker_width != width) corrupt();
  for (int i = 0; i < 4; ++i) reader.byte();
  // Each of the four components is then stored separately, as runs and literal spans.
  for (int component = 0; component < 4; ++component) {
    int x = 0;
    while (x < width) {
      const int count = reader.byte();
      if (count > 128) {
        const int run = count - 128;
        if (run > width - x) corrupt();
        const uint8_t value = reader.byte();
        for (int i = 0; i < run; ++i) rgbe[static_cast<size_t>(x++) * 4 + component] = value;
      } else {
        if (count == 0 || count > width - x) corrupt();
        for (int i = 0; i < count; ++i) rgbe[static_cast<size_t>(x++) * 4 + component] = reader.byte();
      }
    }
  }
}

}  // namespace

bool hasRadianceMagic(std::span<const uint8_t> bytes) {
  const std::string_view start(reinterpret_cast<const char*>(bytes.data()), std::min<size_t>(bytes.size(), 10));
  return start.substr(0, 10) == "#?RADIANCE" || start.substr(0, 6) == "#?RGBE";
}

ImageRGB decodeRadiance(std::span<const uint8_t> bytes, const std::string& source) {
  ByteReader reader(bytes, source);
  readHeader(reader, source);
  const Resolution resolution = parseResolution(reader.line(), source);
  checkEnvmapSize(resolution.width, resolution.height, source);
  // The smallest encoding of a row is all runs (4 marker bytes + 2 bytes per 127 texels per
  // component) or flat (4 bytes a texel), so a file shorter than that for every row is truncated:
  // refused before the image is allocated, so a 40-byte file cannot make us allocate 1.5 GiB.
  const uint64_t flat_row = 4 * static_cast<uint64_t>(resolution.width);
  const bool rle_possible = resolution.width >= 8 && resolution.width < 32768;
  const uint64_t rle_row = 4 + 4 * 2 * ((static_cast<uint64_t>(resolution.width) + 126) / 127);
  const uint64_t min_row = rle_possible ? std::min(flat_row, rle_row) : flat_row;
  if (reader.remaining() / min_row < static_cast<uint64_t>(resolution.height))
    badHdr(source, "the pixel data is truncated (" + std::to_string(reader.remaining()) + " bytes for " +
                       std::to_string(resolution.width) + " x " + std::to_string(resolution.height) + " texels)");

  ImageRGB image(static_cast<int>(resolution.width), static_cast<int>(resolution.height));
  std::vector<uint8_t> rgbe(static_cast<size_t>(image.width) * 4);
  for (int y = 0; y < image.height; ++y) {
    readScanline(reader, image.width, rgbe, source, y);
    for (int x = 0; x < image.width; ++x) {
      const uint8_t* texel = &rgbe[static_cast<size_t>(x) * 4];
      float* out = image.at(x, y);
      if (texel[3] == 0) continue;  // exponent 0 encodes black
      // Radiance's own decoding: mantissa bytes are bin centres, scaled by 2^(e - 128 - 8).
      const float scale = std::ldexp(1.0f, static_cast<int>(texel[3]) - 136);
      for (int c = 0; c < 3; ++c) out[c] = (static_cast<float>(texel[c]) + 0.5f) * scale;
    }
  }
  return image;
}

}  // namespace isd::io
