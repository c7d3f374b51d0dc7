# Header-only shared types (errors, images) and the fixed tonemap.
add_library(isd_core STATIC tonemap.cpp cache_dir.cpp image_metrics.cpp)
target_include_directories(isd_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
