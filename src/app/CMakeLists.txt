# The `isd` command line. Without Vulkan (ISD_WITH_VULKAN=OFF) it keeps the math-core commands and
# `render` says why it cannot run. `isd view` comes from src/view when ISD_WITH_VIEWER is on.
set(ISD_APP_SOURCES main.cpp cmd_metrics.cpp cmd_make_assets.cpp cmd_fma_peak.cpp)
if(ISD_WITH_VULKAN)
  # What every rendering command reads and prepares from its flags: shared with src/view.
  add_library(isd_app_render STATIC args.cpp render_inputs.cpp precompute.cpp)
  target_link_libraries(isd_app_render PUBLIC isd_render isd_content isd_io isd_scene isd_sh isd_core)
  target_include_directories(isd_app_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
  list(APPEND ISD_APP_SOURCES cmd_render.cpp cmd_soak.cpp process_memory.cpp cmd_fma_peak_vulkan.cpp)
else()
  list(APPEND ISD_APP_SOURCES args.cpp cmd_render_without_vulkan.cpp cmd_soak_without_vulkan.cpp
       cmd_fma_peak_without_vulkan.cpp)
endif()
if(NOT ISD_WITH_VIEWER)
  list(APPEND ISD_APP_SOURCES cmd_view_unavailable.cpp)
endif()
add_executable(isd ${ISD_APP_SOURCES})
target_link_libraries(isd PRIVATE isd_core isd_sh_cli isd_content isd_io isd_scene isd_sh)
if(ISD_WITH_VULKAN)
  target_link_libraries(isd PRIVATE isd_app_render)
endif()
if(ISD_WITH_VIEWER)
  target_link_libraries(isd PRIVATE isd_view)
endif()
# The executable sits at build/isd, as the README promises.
set_target_properties(isd PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
