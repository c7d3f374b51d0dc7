// `isd`: one executable, one subcommand per job. main() only dispatches and maps errors to exit codes.
#include <cstdio>
#include <exception>
#include <string>

#include "app/commands.h"
#include "core/error.h"

namespace {

constexpr const char* kUsage =
    "usage: isd <command> [options]\n"
    "commands:\n"
    "  render        render a glTF scene with environment-mapped mirror reflections\n"
    "  view          the same renderer in a window: orbit camera, method switching, split screen\n"
    "  sh            spherical-harmonic tools: `isd sh project`, `isd sh reconstruct`\n"
    "  stress        numerical-stability report of the ISD math core\n"
    "  make-assets   write the built-in default scene (.glb) and envmap (.exr)\n"
    "  metrics       error of an image against a reference (RMSE, PSNR), as JSON\n"
    "  soak          many frames in one process; fails if memory grows (docs/robustness.md)\n"
    "  fma-peak      this CPU's measured FMA throughput, the yardstick for the ISD pass's GFLOP/s\n"
    "run `isd <command> --help` for the options of one command\n";

struct Command {
  const char* name;
  int (*run)(const isd::app::Words&);
};

constexpr Command kCommands[] = {
    {"render", isd::app::runRender},
    {"view", isd::app::runView},
    {"sh", isd::app::runSh},
    {"stress", isd::app::runStress},
    {"make-assets", isd::app::runMakeAssets},
    {"metrics", isd::app::runMetrics},
    {"soak", isd::app::runSoak},
    {"fma-peak", isd::app::runFmaPeak},
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h") {
    std::fputs(kUsage, argc < 2 ? stderr : stdout);
    return argc < 2 ? static_cast<int>(isd::ExitCode::kUsage) : 0;
  }
  const std::string name = argv[1];
  isd::app::Words words(argv + 2, argv + argc);
  try {
    for (const Command& command : kCommands)
      if (name == command.name) return command.run(words);
    std::fprintf(stderr, "isd: unknown command '%s'\n%s", name.c_str(), kUsage);
    return static_cast<int>(isd::ExitCode::kUsage);
  } catch (const isd::Error& error) {
    std::fprintf(stderr, "isd %s: error: %s\n", name.c_str(), error.what());
    return static_cast<int>(error.code());
  } catch (const std::exception& error) {
    std::fprintf(stderr, "isd %s: internal error: %s\n", name.c_str(), error.what());
    return static_cast<int>(isd::ExitCode::kInternal);
  }
}
