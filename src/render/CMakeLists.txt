# Render passes, one per file, on top of the thin Vulkan layer.
add_library(isd_render STATIC camera_setup.cpp compute_pass.cpp curvature_pass.cpp gpu_scene.cpp envmap_texture.cpp gbuffer_pass.cpp shade_pass.cpp
            renderer.cpp interior_mask.cpp irradiance.cpp isd_pass.cpp pixel_lists.cpp adaptive_isd.cpp derived_cache.cpp residual_pass.cpp residual_detail.cpp isd_shader_source.cpp isd_table.cpp band_limited_env.cpp fxaa_pass.cpp cubemap_pass.cpp envmap_sampling.cpp
            fma_peak_pass.cpp)
target_link_libraries(isd_render PUBLIC isd_gpu isd_scene isd_sh isd_shaders isd_core PRIVATE isd_io)
target_include_directories(isd_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
# Robustness (docs/robustness.md): the up-front device-memory estimate and the sealed SPIR-V cache.
target_sources(isd_render PRIVATE memory_estimate.cpp spirv_cache.cpp)
target_link_libraries(isd_render PUBLIC isd_io)
