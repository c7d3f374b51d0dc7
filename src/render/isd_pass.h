// The ISD pass (shaders/isd.comp): integrates the envmap's SH against each mirror pixel's
// anisotropic Gaussian through the precomputed decomposition table. Reads the curvature pass's
// kernel images and overwrites the output at the pixels of one pixel list; counts the path each
// pixel took. `mode` (shared::kIsdMode*) is what this dispatch evaluates: plain ISD over the
// mirror list, or one adaptive path over its own list (the table and env then hold that path's
// degree).
#pragma once

#include <array>
#include <filesystem>

#include <glm/glm.hpp>

#include "gpu/buffer.h"
#include "render/compute_pass.h"
#include "render/curvature_pass.h"
#include "render/gbuffer_pass.h"
#include "render/pixel_lists.h"
#include "sh/sh_coefficients.h"

namespace isd::render {

// The decomposition table as the GPU reads it (layout documented at shared::IsdParams).
struct IsdTableData {
  int lmax = 0;
  int sigma_count = 0;
  int aspect_count = 0;
  float log_sigma_min = 0, log_sigma_step = 0;
  float aspect_min = 0, aspect_step = 0;
  std::vector<glm::vec4> directions;  // D of them (sh::DecompositionTable), canonical kernel frame (xyz)
  std::vector<float> weights;         // pi_l lambda_l^m per cell, band, direction (cells beyond
                                      // sigma_count x aspect_count, like the math core's delta cell, are unused)
};

// The GPU copy of the weights: bands grouped four to a vec4 so one load serves four bands,
//   grouped[((cell * D + m) * G + l/4) * 4 + l%4],  G = (L+4)/4, cell = j * sigma_count + i,
// with zeros for l > L (documented at shared::IsdParams).
std::vector<float> groupWeightsByFour(const IsdTableData& table);

// Whether the table's directions are the centre lobe +z and mirror pairs 2j-1, 2j
// ({d, (-d.x, -d.y, d.z)}, docs/math.md §3.1) with equal weights in every cell and band, exactly:
// then the generated shader reads one set of weights per pair.
bool hasMirrorPairs(const IsdTableData& table);

enum class IsdVariant { kGenerated, kGeneric };

// How many directions the generated shader's loop over mirror pairs is unrolled for (its
// kUnrolledDirections), 0 for a loop. Unrolled, llvmpipe keeps the kernel's accumulators as
// plain values instead of masked stores (0.8-0.9x the pass at L = 7-22); past about 16k basis
// functions over the lobes the unrolled body outgrows the caches and is slower (1.15x at L = 30),
// and its compile takes twice as long (docs/method.md "ISD").
constexpr int kMaxUnrolledLobeBasisFunctions = 16384;
int unrolledDirections(const IsdTableData& table, IsdVariant variant);

struct IsdPathCounts {
  uint32_t delta = 0, table = 0, clamped_top = 0;
};

class IsdPass {
 public:
  IsdPass(gpu::Context& context, const GbufferPass& gbuffer, const CurvaturePass& curvature,
          const gpu::Image& output, const IsdTableData& table, const sh::ShCoefficientsRGB& env, IsdVariant variant,
          const std::filesystem::path& shader_cache_dir, const PixelLists& lists, int mode, int list);

  // Zeroes the path counters and dispatches.
  void record(VkCommandBuffer cmd) const;
  IsdPathCounts pathCounts() const;
  double shaderGenerationMs() const { return shader_generation_ms_; }
  bool shaderFromCache() const { return shader_from_cache_; }

 private:
  const PixelLists& lists_;
  int list_;
  gpu::Buffer params_, directions_, weights_, env_, stats_;
  gpu::DeviceHandle<VkBufferView> directions_view_, weights_view_;
  ComputePass pass_;
  double shader_generation_ms_ = 0;
  bool shader_from_cache_ = false;
};

}  // namespace isd::render
