# The `isd` command line. Without Vulkan (ISD_WITH_VULKAN=OFF) it keeps the math-core commands and
# `render` says why it cannot run.
set(ISD_APP_SOURCES main.cpp args.cpp cmd_metrics.cpp cmd_make_assets.cpp)
if(ISD_WITH_VULKAN)
  list(APPEND ISD_APP_SOURCES cmd_render.cpp render_inputs.cpp precompute.cpp)
  list(APPEND ISD_APP_SOURCES cmd_soak.cpp process_memory.cpp)
else()
  list(APPEND ISD_APP_SOURCES cmd_render_without_vulkan.cpp)
  list(APPEND ISD_APP_SOURCES cmd_soak_without_vulkan.cpp)
endif()
add_executable(isd ${ISD_APP_SOURCES})
target_link_libraries(isd PRIVATE isd_core isd_sh_cli isd_content isd_io isd_scene isd_sh)
if(ISD_WITH_VULKAN)
  target_link_libraries(isd PRIVATE isd_render)
endif()
# The executable sits at build/isd, as the README promises.
set_target_properties(isd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
