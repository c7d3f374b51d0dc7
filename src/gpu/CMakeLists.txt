# The thin Vulkan layer: RAII handles, checked calls, context, buffers, images, pipelines.
add_library(isd_gpu STATIC vk_check.cpp context.cpp buffer.cpp image.cpp pipeline.cpp)
target_link_libraries(isd_gpu PUBLIC isd_core Vulkan::Vulkan)
target_include_directories(isd_gpu PUBLIC ${CMAKE_SOURCE_DIR}/src)
