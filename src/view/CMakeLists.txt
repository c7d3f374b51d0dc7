# `isd view`: the interactive window (GLFW + a Vulkan swapchain) over the headless renderer.
# Built only with ISD_WITH_VIEWER; `isd` links it for the `view` command.
add_library(isd_view STATIC
  cmd_view.cpp
  frame_stats.cpp
  frame_upload.cpp
  glfw_window.cpp
  orbit_camera.cpp
  split_view.cpp
  swapchain.cpp
  view_controls.cpp
  view_methods.cpp
  view_renderer.cpp
  viewer.cpp)
target_link_libraries(isd_view PUBLIC isd_app_render isd_render isd_gpu glfw)
target_include_directories(isd_view PUBLIC ${CMAKE_SOURCE_DIR}/src)
