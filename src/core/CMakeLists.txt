# Header-only shared types (errors, images) and the fixed tonemap.
add_library(isd_core STATIC tonemap.cpp cache_dir.cpp image_metrics.cpp fma_peak.cpp)
# The FMA kernel relies on a * x + b contracting to one fused multiply-add.
set_source_files_properties(fma_peak.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=fast)
find_package(Threads REQUIRED)
target_link_libraries(isd_core PUBLIC Threads::Threads)
target_include_directories(isd_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
