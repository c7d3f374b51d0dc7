#include "io/atomic_file.h"

#include <atomic>
#include <cerrno>
#include <cstring>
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

// The checks both writing and checkWritable make before a file is created: a file name, its folder
// (created), and no directory in the way.
void prepareTarget(const std::filesystem::path& path) {
  if (path.filename().empty()) writeError(path, "the path names no file");
  std::error_code error;
  const std::filesystem::path folder = path.parent_path();
  if (!folder.empty()) {
    std::filesystem::create_directories(folder, error);
    if (error) writeError(path, "cannot create folder '" + folder.string() + "': " + error.message());
  }
  if (std::filesystem::is_directory(path, error)) writeError(path, "it is a directory");
}

// A writer's message names the file it was given, the temporary one; the user named the target.
std::string naming(std::string message, const std::filesystem::path& temp_path, const std::filesystem::path& path) {
  const std::string temp = temp_path.string(), target = path.string();
  for (size_t at = message.find(temp); at != std::string::npos; at = message.find(temp, at + target.size()))
    message.replace(at, temp.size(), target);
  return message;
}

}  // namespace

void checkWritable(const std::filesystem::path& path) {
  prepareTarget(path);
  const std::filesystem::path temp_path = tempPathFor(path);
  errno = 0;
  std::ofstream probe(temp_path, std::ios::binary);
  const int reason = probe ? 0 : (errno != 0 ? errno : EACCES);
  probe.close();
  std::error_code ignored;
  std::filesystem::remove(temp_path, ignored);
  if (reason != 0) writeError(path, "cannot create a file in its folder: " + std::string(std::strerror(reason)));
}

void writeFileAtomically(const std::filesystem::path& path,
                         const std::function<void(const std::filesystem::path&)>& write_to) {
  prepareTarget(path);
  std::error_code error;
  const std::filesystem::path temp_path = tempPathFor(path);
  auto remove_temp = [&] {
    std::error_code ignored;
    std::filesystem::remove(temp_path, ignored);
  };
  try {
    write_to(temp_path);
  } catch (const Error& failure) {
    remove_temp();
    throw Error(failure.code(), naming(failure.what(), temp_path, path));
  } catch (const std::exception& failure) {
    remove_temp();
    writeError(path, naming(failure.what(), temp_path, path));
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
