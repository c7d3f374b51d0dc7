#include "render/isd_pass.h"

#include <cstring>

#include "core/error.h"
#include "render/isd_shader_source.h"
#include "shaders/isd_comp.spv.h"
#include "shared.h"

namespace isd::render {

std::vector<float> groupWeightsByFour(const IsdTableData& table) {
  const int directions = static_cast<int>(table.directions.size()), groups = (table.lmax + 4) / 4;
  const size_t cells = static_cast<size_t>(table.sigma_count) * table.aspect_count;
  std::vector<float> grouped(cells * directions * groups * 4, 0.0f);
  for (size_t cell = 0; cell < cells; ++cell)
    for (int l = 0; l <= table.lmax; ++l)
      for (int m = 0; m < directions; ++m)
        grouped[((cell * directions + m) * groups + l / 4) * 4 + l % 4] =
            table.weights[(cell * (table.lmax + 1) + l) * directions + m];
  return grouped;
}

bool hasMirrorPairs(const IsdTableData& table) {
  const int directions = static_cast<int>(table.directions.size());
  if (directions % 2 == 0 || table.directions[0] != glm::vec4(0, 0, 1, 0)) return false;
  for (int m = 1; m + 1 < directions; m += 2) {
    const glm::vec4 d = table.directions[m], mirror = table.directions[m + 1];
    if (mirror.x != -d.x || mirror.y != -d.y || mirror.z != d.z) return false;
  }
  for (size_t row = 0; row < table.weights.size(); row += directions)  // one cell's band: its D weights
    for (int m = 1; m + 1 < directions; m += 2)
      if (table.weights[row + m] != table.weights[row + m + 1]) return false;
  return true;
}

int unrolledDirections(const IsdTableData& table, IsdVariant variant) {
  const int directions = static_cast<int>(table.directions.size());
  const int64_t lobe_basis_functions = int64_t(directions) * (table.lmax + 1) * (table.lmax + 1);
  const bool unroll = variant == IsdVariant::kGenerated && hasMirrorPairs(table) &&
                      lobe_basis_functions <= kMaxUnrolledLobeBasisFunctions;
  return unroll ? directions : 0;
}

IsdPass::IsdPass(gpu::Context& context, const GbufferPass& gbuffer, const CurvaturePass& curvature,
                 const gpu::Image& output, const IsdTableData& table, const sh::ShCoefficientsRGB& env,
                 IsdVariant variant, const std::filesystem::path& shader_cache_dir, const PixelLists& lists,
                 int mode, int list)
    : lists_(lists), list_(list) {
  const int directions = static_cast<int>(table.directions.size());
  if (env.lmax != table.lmax || directions == 0 ||
      table.weights.size() < static_cast<size_t>(table.sigma_count) * table.aspect_count * (table.lmax + 1) * directions ||
      table.sigma_count < 2 || table.aspect_count < 2)
    throw Error(ExitCode::kInternal, "ISD table and envmap coefficients disagree on their sizes");

  shared::IsdParams params{};
  params.grid = glm::ivec4(table.sigma_count, table.aspect_count, directions, table.lmax);
  params.range = glm::vec4(table.log_sigma_min, table.log_sigma_step, table.aspect_min, table.aspect_step);
  params.size = glm::ivec4(output.width(), output.height(), list, 0);
  std::vector<glm::vec4> env_rgb;
  for (const auto& c : env.rgb) env_rgb.emplace_back(c[0], c[1], c[2], 0.0f);

  params_ = gpu::Buffer::createWithData(context, &params, sizeof(params), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT);
  directions_ = gpu::Buffer::createWithData(context, table.directions.data(),
                                            table.directions.size() * sizeof(glm::vec4),
                                            VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
  directions_view_ = gpu::createTexelBufferView(context, directions_, VK_FORMAT_R32G32B32A32_SFLOAT,
                                                sizeof(glm::vec4), "the ISD direction set");
  std::vector<float> grouped = groupWeightsByFour(table);
  // Uniform texel buffers, not storage buffers: llvmpipe (Mesa 22.3) reads a storage buffer
  // lane by lane behind two branches per component, a texel fetch as a plain vector gather; the
  // pass gathers 16 vec4 per direction (docs/method.md, "Three lavapipe limits").
  weights_ = gpu::Buffer::createWithData(context, grouped.data(), grouped.size() * sizeof(float),
                                         VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT);
  weights_view_ = gpu::createTexelBufferView(context, weights_, VK_FORMAT_R32G32B32A32_SFLOAT, 4 * sizeof(float),
                                             "the ISD decomposition table");
  env_ = gpu::Buffer::createWithData(context, env_rgb.data(), env_rgb.size() * sizeof(glm::vec4),
                                     VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
  stats_ = gpu::Buffer(context, shared::kIsdPathCount * sizeof(uint32_t),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                       gpu::Buffer::Memory::kHostVisible);

  const std::array<VkDescriptorSetLayoutBinding, 10> bindings{{
      computeBinding(shared::kBindingIsdParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER),
      computeBinding(shared::kBindingIsdKernelAxis, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingIsdKernelMajor, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingIsdAlbedo, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingIsdDirections, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER),
      computeBinding(shared::kBindingIsdTable, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER),
      computeBinding(shared::kBindingIsdEnv, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
      computeBinding(shared::kBindingIsdOutput, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE),
      computeBinding(shared::kBindingIsdStats, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
      computeBinding(shared::kBindingIsdLists, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER),
  }};
  const int32_t constants[4] = {table.lmax, mode, static_cast<int32_t>(hasMirrorPairs(table) ? VK_TRUE : VK_FALSE),
                                unrolledDirections(table, variant)};
  const VkSpecializationMapEntry entries[4] = {{0, 0, sizeof(int32_t)},
                                               {1, sizeof(int32_t), sizeof(int32_t)},
                                               {2, 2 * sizeof(int32_t), sizeof(VkBool32)},
                                               {3, 3 * sizeof(int32_t), sizeof(int32_t)}};
  VkSpecializationInfo specialization{4, entries, sizeof(constants), constants};
  if (variant == IsdVariant::kGenerated && table.lmax > kMaxGeneratedDegree)
    throw Error(ExitCode::kUsage, "the generated ISD shader goes up to L = " + std::to_string(kMaxGeneratedDegree) +
                                      " (lavapipe's compile time explodes beyond); use the generic variant");
  if (variant == IsdVariant::kGenerated) {
    GeneratedShader shader = generatedIsdShader(env, shader_cache_dir);
    shader_generation_ms_ = shader.generate_ms;
    shader_from_cache_ = shader.from_cache;
    pass_ = ComputePass(context, shader.spirv, bindings, 0, &specialization);
  } else {
    pass_ = ComputePass(context, kSpirv_isd_comp, bindings, 0, &specialization);
  }

  gpu::DescriptorSet& set = pass_.descriptors();
  const VkImageLayout general = VK_IMAGE_LAYOUT_GENERAL;
  const VkDescriptorType storage_image = VK_DESCRIPTOR_TYPE_STORAGE_IMAGE;
  const VkDescriptorType storage_buffer = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  set.writeBuffer(shared::kBindingIsdParams, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, params_.get(), params_.size());
  set.writeImage(shared::kBindingIsdKernelAxis, storage_image, curvature.kernelAxis().view(), general);
  set.writeImage(shared::kBindingIsdKernelMajor, storage_image, curvature.kernelMajor().view(), general);
  set.writeImage(shared::kBindingIsdAlbedo, storage_image, gbuffer.albedo().view(), general);
  set.writeTexelBuffer(shared::kBindingIsdDirections, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, directions_view_.get());
  set.writeTexelBuffer(shared::kBindingIsdTable, VK_DESCRIPTOR_TYPE_UNIFORM_TEXEL_BUFFER, weights_view_.get());
  set.writeBuffer(shared::kBindingIsdEnv, storage_buffer, env_.get(), env_.size());
  set.writeImage(shared::kBindingIsdOutput, storage_image, output.view(), general);
  set.writeBuffer(shared::kBindingIsdStats, storage_buffer, stats_.get(), stats_.size());
  set.writeBuffer(shared::kBindingIsdLists, storage_buffer, lists.buffer().get(), lists.buffer().size());
}

void IsdPass::record(VkCommandBuffer cmd) const {
  vkCmdFillBuffer(cmd, stats_.get(), 0, VK_WHOLE_SIZE, 0);
  VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_SHADER_WRITE_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, 0, 1, &barrier, 0,
                       nullptr, 0, nullptr);
  pass_.recordIndirect(cmd, {}, lists_.buffer().get(), PixelLists::recordOffset(list_));
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cmd, VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0,
                       nullptr, 0, nullptr);
}

IsdPathCounts IsdPass::pathCounts() const {
  uint32_t counts[shared::kIsdPathCount];
  std::memcpy(counts, stats_.mapped(), sizeof(counts));
  return {counts[shared::kIsdPathDelta], counts[shared::kIsdPathTable], counts[shared::kIsdPathClampedTop]};
}

}  // namespace isd::render
