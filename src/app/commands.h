// The `isd` subcommands. Each takes the words after its name and returns the exit status; errors
// are thrown as isd::Error and turned into a message and exit code by main().
#pragma once

#include <string>
#include <vector>

namespace isd::app {

using Words = std::vector<std::string>;

int runRender(const Words& words);   // cmd_render.cpp (needs Vulkan)
int runView(const Words& words);     // src/view: the interactive window (needs Vulkan and GLFW)
int runSh(const Words& words);       // src/sh_cli: `isd sh project|reconstruct|directions|residual-share`
int runStress(const Words& words);   // src/sh_cli: `isd stress`
int runMakeAssets(const Words& words);  // cmd_make_assets.cpp: write the default scene and envmap
int runMetrics(const Words& words);     // cmd_metrics.cpp: image error against a reference
int runSoak(const Words& words);        // cmd_soak.cpp: many frames in one process, memory flat
int runFmaPeak(const Words& words);     // cmd_fma_peak.cpp: the CPU's measured FMA throughput
// `isd fma-peak --vulkan`: a compute shader's FMA rate on the device (cmd_fma_peak_vulkan.cpp).
void printShaderFmaPeak(const std::string& device_substring, int trials);

}  // namespace isd::app
