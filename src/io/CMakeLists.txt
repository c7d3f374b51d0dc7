# Image files: envmap readers (OpenEXR, Radiance .hdr) and the atomic EXR/PNG writers.
# stb_impl.cpp holds the one copy of the stb_image/stb_image_write implementations for the whole
# program (tinygltf in src/scene uses them too).
add_library(isd_io STATIC
  atomic_file.cpp
  envmap_io.cpp
  exr_codec.cpp
  exr_header_check.cpp
  file_bytes.cpp
  image_write.cpp
  radiance_codec.cpp
  stb_impl.cpp)
target_link_libraries(isd_io PUBLIC isd_core PRIVATE OpenEXR::OpenEXR)
target_include_directories(isd_io PUBLIC /usr/include/stb)
