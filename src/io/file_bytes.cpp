#include "io/file_bytes.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "core/error.h"

namespace isd::io {
namespace {

[[noreturn]] void accessError(const std::filesystem::path& path, const std::string& why) {
  throw Error(ExitCode::kFileAccess, "cannot read '" + path.string() + "': " + why);
}

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};

}  // namespace

std::vector<uint8_t> readFileBytes(const std::filesystem::path& path, uint64_t max_bytes,
                                   ExitCode too_large_code) {
  std::error_code status_error;
  const auto status = std::filesystem::status(path, status_error);
  if (status_error || !std::filesystem::exists(status)) accessError(path, "no such file");
  if (std::filesystem::is_directory(status)) accessError(path, "it is a directory, not a file");
  if (!std::filesystem::is_regular_file(status)) accessError(path, "not a regular file");

  std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) accessError(path, std::strerror(errno));

  // The size comes from the open handle, so a file swapped after the status check cannot make us
  // allocate more than we checked.
  if (std::fseek(file.get(), 0, SEEK_END) != 0) accessError(path, "cannot seek");
  const long size = std::ftell(file.get());
  if (size < 0) accessError(path, "cannot determine its size");
  if (static_cast<uint64_t>(size) > max_bytes)
    throw Error(too_large_code,
                "'" + path.string() + "' is " + std::to_string(size) +
                    " bytes, more than the limit of " + std::to_string(max_bytes) + " bytes");
  std::rewind(file.get());

  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  if (!bytes.empty() && std::fread(bytes.data(), 1, bytes.size(), file.get()) != bytes.size())
    accessError(path, "read failed after " + std::to_string(size) + " bytes were expected");
  return bytes;
}

}  // namespace isd::io
