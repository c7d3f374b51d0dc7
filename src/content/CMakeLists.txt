# The project's own default content (Vulkan-free): a generated glTF scene (as GLB bytes) and a
# generated HDR lat-long envmap.
add_library(isd_content STATIC
  default_envmap.cpp
  default_scene.cpp
  gltf_assembler.cpp
  mesh_builder.cpp)
target_link_libraries(isd_content PUBLIC isd_core PRIVATE nlohmann_json::nlohmann_json)
