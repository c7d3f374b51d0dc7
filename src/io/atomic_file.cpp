#include "io/atomic_file.h"

#include <atomic>
#include <fstream>
#include <string>

#include <unistd.h>

#include "core/error.h"

namespace isd::io {
namespace {

// Unique per process and per call, so concurrent writers of the same target never share a temp.
std::filesystem::path tempPathFor(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  // Built by appending: GCC 12 warns falsely (-Wrestrict) on `"." + std::string`.
  std::string name(".");
  name += path.filename().string();
  name += ".tmp-" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  return path.parent_path() / name;
}

[[noreturn]] void writeError(const std::filesystem::path& path, const std::string& why) {
  throw Error(ExitCode::kFileAccess, "cannot write '" + path.string() + "': " + why);
}

}  // namespace

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path&)>& write_to) {
  if (path.filename().empty()) writeError(path, "the path names no file");
  std::error_code error;
  const std::filesystem::path folder = path.parent_path();
  if (!folder.empty()) {
    std::filesystem::create_directories(folder, error);
    if (error) writeError(path, "cannot create folder '" + folder.string() + "': " + error.message());
  }
  if (std::filesystem::is_directory(path, error)) writeError(path, "it is a directory");

  const std::filesystem::path temp_path = tempPathFor(path);
  auto remove_temp = [&] {
    std::error_code ignored;
    std::filesystem::remove(temp_path, ignored);
  };
  try {
    write_to(temp_path);
  } catch (const Error&) {
    remove_temp();
    throw;
  } catch (const std::exception& failure) {
    remove_temp();
    writeError(path, failure.what());
  }
  std::filesystem::rename(temp_path, path, error);
  if (error) {
    remove_temp();
    writeError(path, "cannot move the finished file into place: " + error.message());
  }
}

bool writeBytesAtomically(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  try {
    writeFileAtomically(path, [&](const std::filesystem::path& temp_path) {
      std::ofstream out(temp_path, std::ios::binary);
      out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
      out.close();
      if (!out) throw Error(ExitCode::kFileAccess, "cannot write " + temp_path.string());
    });
    return true;
  } catch (const Error&) {
    return false;
  }
}

}  // namespace isd::io
