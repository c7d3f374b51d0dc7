# glTF 2.0 loading (tinygltf) into the renderer's flattened Scene, plus camera framing. Vulkan-free.
# tinygltf uses stb_image/stb_image_write, whose one implementation lives in isd_io.
add_library(isd_scene STATIC
  accessor_reader.cpp
  frame_camera.cpp
  glb_container.cpp
  gltf_loader.cpp
  gltf_precheck.cpp
  primitive_geometry.cpp
  scene_builder.cpp
  scene_uri.cpp
  tinygltf_load.cpp)
target_link_libraries(isd_scene PUBLIC isd_core PRIVATE isd_io nlohmann_json::nlohmann_json)
