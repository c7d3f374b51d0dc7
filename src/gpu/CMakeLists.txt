# The thin Vulkan layer: RAII handles, checked calls, context, buffers, images, pipelines, and the
# run-time GLSL compiler for generated shaders.
add_library(isd_gpu STATIC vk_check.cpp context.cpp memory_budget.cpp buffer.cpp image.cpp pipeline.cpp glsl_compiler.cpp timestamp_queries.cpp)
target_link_libraries(isd_gpu PUBLIC isd_core Vulkan::Vulkan
  PRIVATE glslang::glslang glslang::SPIRV glslang::glslang-default-resource-limits)
target_include_directories(isd_gpu PUBLIC ${CMAKE_SOURCE_DIR}/src)
