// Errors that reach the user: one exception type carrying a message that names the input and the
// problem, and the process exit code that class of problem maps to. Every module throws isd::Error
// for bad input; only the CLI turns it into a message and an exit status.
#pragma once

#include <stdexcept>
#include <string>

namespace isd {

// Distinct, documented exit codes (README "Exit codes"); tests assert on them.
enum class ExitCode : int {
  kOk = 0,
  kUsage = 2,          // bad command line: unknown flag, bad number, zero/negative size
  kFileAccess = 3,     // missing or unreadable file, output not writable
  kBadScene = 4,       // glTF/GLB that is malformed, out of range, unsafe or non-finite
  kBadEnvmap = 5,      // envmap that is not an image, has an absurd size, or bad SH data
  kNoDevice = 6,       // no Vulkan instance or device usable
  kDeviceLimit = 7,    // request beyond what the device or the documented limits allow
  kVulkan = 8,         // a Vulkan call failed at run time
  kValidation = 9,     // validation layers reported messages while ISD_VALIDATION_FATAL is set
  kInternal = 70,      // a bug: an invariant broke
};

class Error : public std::runtime_error {
 public:
  Error(ExitCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  ExitCode code() const { return code_; }

 private:
  ExitCode code_;
};

}  // namespace isd
