// `isd stress`: the numerical-stability report of the math core. Prints every table, writes
// docs/stability.md (or --out-dir) and plots it with plot_stability.py when matplotlib exists.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <fstream>

#include "app/args.h"
#include "app/commands.h"
#include "core/error.h"
#include "sh_cli/stress_report.h"

namespace isd::app {
namespace {

constexpr const char* kStressUsage =
    "usage: isd stress [--out-dir DIR] [--quick] [--threads N] [--reference FILE] [--envmap FILE]\n"
    "  numerical-stability report of the ISD math core: prints tables and writes DIR/stability.md\n"
    "  (default DIR = docs) plus plots DIR/stability_*.png (needs /usr/bin/python3 with matplotlib).\n"
    "  --reference: mpmath SH vectors (default tests/sh/data/sh_reference_values.txt)\n"
    "  --envmap: a real envmap for timing/ISD/Gibbs (default: the shared assets when present)\n"
    "  --quick: smaller sweeps, for a smoke run\n";

constexpr const char* kSharedEnvmaps[] = {"studio_small_03_1k.hdr", "venice_sunset_1k.hdr"};

}  // namespace

int runStress(const Words& words) {
  if (!words.empty() && (words[0] == "--help" || words[0] == "-h")) {
    std::fputs(kStressUsage, stdout);
    return 0;
  }
  const Args args(words, {"out-dir", "threads", "reference", "envmap", "plot-script"}, {"quick"});
  sh_cli::StressOptions options;
  options.quick = args.has("quick");
  options.threads = args.getInt("threads", 2);
  if (options.threads < 1 || options.threads > 64) throw Error(ExitCode::kUsage, "--threads must be in [1, 64]");
  options.reference_file = args.getString("reference", "tests/sh/data/sh_reference_values.txt");
  if (auto envmap = args.get("envmap")) {
    options.envmaps.push_back(*envmap);
  } else {
    const std::filesystem::path shared = "../shared/assets/envmaps";
    for (const char* name : kSharedEnvmaps)
      if (std::filesystem::exists(shared / name)) options.envmaps.push_back(shared / name);
  }
  const std::filesystem::path out_dir = args.getString("out-dir", "docs");
  std::error_code created;
  std::filesystem::create_directories(out_dir, created);
  if (created) throw Error(ExitCode::kFileAccess, "cannot create " + out_dir.string() + ": " + created.message());
  // The CSV series behind the plots are scratch data: kept out of the source tree.
  const std::filesystem::path data_dir = std::filesystem::temp_directory_path() / "isd_stress_data";
  std::filesystem::create_directories(data_dir);

  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress stays visible when piped to a file
  const auto start = std::chrono::steady_clock::now();
  sh_cli::StressReport report(data_dir);
  sh_cli::stressShAccuracy(report, options);
  sh_cli::stressConditioning(report, options);
  sh_cli::stressProjection(report, options);
  sh_cli::stressGibbs(report, options);
  sh_cli::stressIsdError(report, options);
  sh_cli::stressDegenerate(report, options);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const std::string script = args.getString("plot-script", "src/sh_cli/plot_stability.py");
  const std::string command = "/usr/bin/python3 '" + script + "' '" + data_dir.string() + "' '" + out_dir.string() + "'";
  const bool plotted = std::filesystem::exists(script) && std::system(command.c_str()) == 0;

  std::ofstream md(out_dir / "stability.md");
  md << "# Numerical stability of the ISD math core\n\n"
     << "Written by `isd stress" << (options.quick ? " --quick" : "") << "` (src/sh_cli/cmd_stress.cpp) in "
     << static_cast<int>(seconds) << " s; rerun it to refresh every number and plot here. Conventions and "
     << "definitions: docs/math.md. The CSV series behind the plots are written to " << data_dir.string() << ".\n"
     << (plotted ? "" : "\n**Plots missing**: /usr/bin/python3 with matplotlib was not available; the tables hold the data.\n")
     << "\nThe machine is a 2-core VM shared with other jobs: timings are upper bounds (a second thread often "
     << "found its core busy), accuracy figures are exact reruns.\n\n## Summary\n\n";
  for (const std::string& finding : report.findings()) md << "- " << finding << "\n";
  md << report.markdown();
  md.close();
  if (!md) throw Error(ExitCode::kFileAccess, "cannot write " + (out_dir / "stability.md").string());
  std::printf("\nwrote %s (%.0f s)%s\n", (out_dir / "stability.md").string().c_str(), seconds,
              plotted ? " with plots" : " (no plots)");
  return 0;
}

}  // namespace isd::app
