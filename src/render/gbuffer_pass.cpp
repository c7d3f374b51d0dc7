#include "render/gbuffer_pass.h"

#include <array>

#include "shaders/gbuffer_frag.spv.h"
#include "shaders/gbuffer_vert.spv.h"
#include "gpu/vk_check.h"

namespace isd::render {

GbufferPass::GbufferPass(gpu::Context& context, const GpuScene& scene, uint32_t width, uint32_t height)
    : scene_(scene), width_(width), height_(height) {
  const VkImageUsageFlags color_usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                        VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  position_ = gpu::Image(context, width, height, kPositionFormat, color_usage);
  normal_ = gpu::Image(context, width, height, kNormalFormat, color_usage);
  albedo_ = gpu::Image(context, width, height, kAlbedoFormat, color_usage);
  depth_ = gpu::Image(context, width, height, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT);
  createRenderPass(context);
  createPipeline(context, static_cast<uint32_t>(scene.textures.size()));
}

void GbufferPass::createRenderPass(gpu::Context& context) {
  std::array<VkAttachmentDescription, 4> attachments{};
  const VkFormat formats[4] = {kPositionFormat, kNormalFormat, kAlbedoFormat, kDepthFormat};
  for (int i = 0; i < 4; ++i) {
    attachments[i].format = formats[i];
    attachments[i].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[i].storeOp = i < 3 ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[i].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachments[i].finalLayout = i < 3 ? VK_IMAGE_LAYOUT_GENERAL : VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  }
  std::array<VkAttachmentReference, 3> color_refs{{{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                                   {1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                                   {2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}}};
  VkAttachmentReference depth_ref{3, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = static_cast<uint32_t>(color_refs.size());
  subpass.pColorAttachments = color_refs.data();
  subpass.pDepthStencilAttachment = &depth_ref;

  // In: earlier readers of the G-buffer (a previous frame's compute passes) finish before we clear.
  // Out: our colour writes are visible to the compute passes and transfers that follow.
  std::array<VkSubpassDependency, 2> dependencies{};
  dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[0].dstSubpass = 0;
  dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT |
                                 VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependencies[0].srcAccessMask = VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                 VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT |
                                 VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependencies[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT |
                                  VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                  VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  dependencies[1].srcSubpass = 0;
  dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dependencies[1].dstStageMask = VK_PIPELINE_STAGE_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependencies[1].dstAccessMask = VK_ACCESS_SHADER_READ_BIT | VK_ACCESS_TRANSFER_READ_BIT;

  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = static_cast<uint32_t>(attachments.size());
  info.pAttachments = attachments.data();
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = static_cast<uint32_t>(dependencies.size());
  info.pDependencies = dependencies.data();
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(context.device(), &info, nullptr, &render_pass));
  render_pass_ = gpu::DeviceHandle<VkRenderPass>(context.device(), render_pass, vkDestroyRenderPass);

  std::array<VkImageView, 4> views{position_.view(), normal_.view(), albedo_.view(), depth_.view()};
  VkFramebufferCreateInfo fb_info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb_info.renderPass = render_pass;
  fb_info.attachmentCount = static_cast<uint32_t>(views.size());
  fb_info.pAttachments = views.data();
  fb_info.width = width_;
  fb_info.height = height_;
  fb_info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFramebuffer(context.device(), &fb_info, nullptr, &framebuffer));
  framebuffer_ = gpu::DeviceHandle<VkFramebuffer>(context.device(), framebuffer, vkDestroyFramebuffer);
}

void GbufferPass::createPipeline(gpu::Context& context, uint32_t texture_count) {
  std::array<VkDescriptorSetLayoutBinding, 2> bindings{};
  bindings[0] = {shared::kBindingMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                 nullptr};
  bindings[1] = {shared::kBindingTextures, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, texture_count,
                 VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  set_layout_ = gpu::createDescriptorSetLayout(context, bindings);
  pipeline_layout_ = gpu::createPipelineLayout(context, set_layout_.get(), sizeof(shared::GbufferPush),
                                               VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
  descriptors_ = gpu::DescriptorSet(context, set_layout_.get(), bindings);
  descriptors_.writeBuffer(shared::kBindingMaterials, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, scene_.materials.get(),
                           scene_.materials.size());
  for (uint32_t i = 0; i < texture_count; ++i)
    descriptors_.writeImage(shared::kBindingTextures, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER,
                            scene_.textures[i].view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                            scene_.texture_sampler.get(), i);

  auto vert = gpu::createShaderModule(context, kSpirv_gbuffer_vert);
  auto frag = gpu::createShaderModule(context, kSpirv_gbuffer_frag);
  int32_t texture_count_constant = static_cast<int32_t>(texture_count);
  VkSpecializationMapEntry entry{0, 0, sizeof(int32_t)};
  VkSpecializationInfo specialization{1, &entry, sizeof(int32_t), &texture_count_constant};
  std::array<VkPipelineShaderStageCreateInfo, 2> stages{};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_VERTEX_BIT,
               vert.get(), "main", nullptr};
  stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0, VK_SHADER_STAGE_FRAGMENT_BIT,
               frag.get(), "main", &specialization};

  VkVertexInputBindingDescription vertex_binding{0, sizeof(scene::Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  std::array<VkVertexInputAttributeDescription, 5> attributes{{
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::Vertex, normal)},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::Vertex, uv)},
      {3, 0, VK_FORMAT_R32_UINT, offsetof(scene::Vertex, material)},
      {4, 0, VK_FORMAT_R32_UINT, offsetof(scene::Vertex, surface_id)},
  }};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &vertex_binding;
  vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
  vertex_input.pVertexAttributeDescriptions = attributes.data();

  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport viewport{0.0f, 0.0f, static_cast<float>(width_), static_cast<float>(height_), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, {width_, height_}};
  VkPipelineViewportStateCreateInfo viewport_state{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport_state.viewportCount = 1;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = 1;
  viewport_state.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  // glTF fronts are counter-clockwise seen from the viewer. Vulkan's facing is the sign of the
  // area in framebuffer coordinates (y down), and our projection flips y as well (row 0 at the
  // top), so the two flips cancel: counter-clockwise. (Checked by the curvature test, whose dn/dx
  // changes sign if a front face reads as a back face.)
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_GREATER;  // reverse-Z
  std::array<VkPipelineColorBlendAttachmentState, 3> blend{};
  for (auto& attachment : blend) attachment.colorWriteMask = 0xF;
  VkPipelineColorBlendStateCreateInfo blend_state{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend_state.attachmentCount = static_cast<uint32_t>(blend.size());
  blend_state.pAttachments = blend.data();

  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = static_cast<uint32_t>(stages.size());
  info.pStages = stages.data();
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport_state;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend_state;
  info.layout = pipeline_layout_.get();
  info.renderPass = render_pass_.get();
  // glTF's doubleSided: single-sided materials cull their back faces (which also spares the
  // rasterizer the hidden half of every closed mesh); double-sided ones draw them, normal flipped.
  for (bool double_sided : {false, true}) {
    raster.cullMode = double_sided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT;
    VkPipeline pipeline = VK_NULL_HANDLE;
    VK_CHECK(vkCreateGraphicsPipelines(context.device(), VK_NULL_HANDLE, 1, &info, nullptr, &pipeline));
    pipelines_[double_sided] = gpu::DeviceHandle<VkPipeline>(context.device(), pipeline, vkDestroyPipeline);
  }
}

void GbufferPass::record(VkCommandBuffer cmd, const shared::GbufferPush& push) const {
  std::array<VkClearValue, 4> clears{};  // zero: background, surface id 0; depth 0 is "far" (reverse-Z)
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = render_pass_.get();
  begin.framebuffer = framebuffer_.get();
  begin.renderArea = {{0, 0}, {width_, height_}};
  begin.clearValueCount = static_cast<uint32_t>(clears.size());
  begin.pClearValues = clears.data();
  vkCmdBeginRenderPass(cmd, &begin, VK_SUBPASS_CONTENTS_INLINE);
  VkDescriptorSet set = descriptors_.get();
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_layout_.get(), 0, 1, &set, 0, nullptr);
  vkCmdPushConstants(cmd, pipeline_layout_.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                     sizeof(push), &push);
  VkDeviceSize offset = 0;
  VkBuffer vertex_buffer = scene_.vertices.get();
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertex_buffer, &offset);
  vkCmdBindIndexBuffer(cmd, scene_.indices.get(), 0, VK_INDEX_TYPE_UINT32);
  int bound = -1;  // descriptor sets and push constants stay valid across the two compatible pipelines
  for (const DrawRange& draw : scene_.draws) {
    if (bound != int(draw.double_sided)) {
      bound = int(draw.double_sided);
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines_[bound].get());
    }
    vkCmdDrawIndexed(cmd, draw.index_count, 1, draw.first_index, 0, 0);
  }
  vkCmdEndRenderPass(cmd);
}

}  // namespace isd::render
