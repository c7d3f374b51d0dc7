#include "io/exr_header_check.h"

#include <cstring>

#include "core/error.h"

namespace isd::io {
namespace {

// Version-field flags (OpenEXR file layout): long attribute names, multi-part.
constexpr uint32_t kLongNamesFlag = 0x400;
constexpr uint32_t kMultiPartFlag = 0x1000;

class HeaderWalker {
 public:
  HeaderWalker(std::span<const uint8_t> bytes, const std::string& source, size_t max_name)
      : bytes_(bytes), source_(source), max_name_(max_name) {}

  // One header: attributes until the terminating empty name. Returns false when the header is
  // empty (the end of a multi-part header list).
  bool header() {
    for (int attributes = 0;; ++attributes) {
      const size_t name_length = string("attribute name");
      if (name_length == 0) return attributes > 0;
      string("attribute type");
      if (bytes_.size() - position_ < 4) fail("the header ends inside an attribute size");
      int32_t size = 0;
      std::memcpy(&size, bytes_.data() + position_, 4);  // little-endian, as the format is
      position_ += 4;
      if (size < 0 || static_cast<uint64_t>(size) > bytes_.size() - position_)
        fail("an attribute declares " + std::to_string(size) + " bytes but only " +
             std::to_string(bytes_.size() - position_) + " remain in the file");
      position_ += static_cast<size_t>(size);
    }
  }

 private:
  size_t string(const char* what) {
    const size_t start = position_;
    while (position_ < bytes_.size() && bytes_[position_] != 0) {
      if (position_ - start >= max_name_) fail(std::string(what) + " longer than the format allows");
      ++position_;
    }
    if (position_ >= bytes_.size()) fail(std::string("the header ends inside an ") + what);
    ++position_;  // the terminating 0
    return position_ - 1 - start;
  }
  [[noreturn]] void fail(const std::string& why) const {
    throw Error(ExitCode::kBadEnvmap, "'" + source_ + "' is not a readable OpenEXR image: " + why);
  }

  std::span<const uint8_t> bytes_;
  const std::string& source_;
  size_t max_name_;
  size_t position_ = 8;  // after magic and version
};

}  // namespace

void checkExrHeaderFits(std::span<const uint8_t> bytes, const std::string& source) {
  if (bytes.size() < 8) throw Error(ExitCode::kBadEnvmap, "'" + source + "' is too short for an OpenEXR image");
  uint32_t version = 0;
  std::memcpy(&version, bytes.data() + 4, 4);
  HeaderWalker walker(bytes, source, (version & kLongNamesFlag) ? 255 : 31);
  if (!(version & kMultiPartFlag)) {
    walker.header();
    return;
  }
  while (walker.header()) {
  }
}

}  // namespace isd::io
