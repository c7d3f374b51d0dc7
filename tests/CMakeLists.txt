include(GoogleTest)

# Every test binary gets the shared assets path; a test that needs a missing asset skips with a
# message (GTEST_SKIP), never passes silently. VULKAN labels its tests `vulkan` (they create a
# Vulkan device; scripts/sanitize.sh runs them without LeakSanitizer, see there).
function(isd_add_test name)
  cmake_parse_arguments(T "VULKAN" "" "SOURCES;LIBS" ${ARGN})
  # One value per property: gtest discovery flattens list values (an ENVIRONMENT of two
  # variables silently lost the second), hence ISD_VALIDATION_FATAL alone (it implies validation).
  set(properties ENVIRONMENT ISD_VALIDATION_FATAL=1)
  if(T_VULKAN)
    list(APPEND properties LABELS vulkan)
  endif()
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    ISD_SHARED_ASSETS_DIR="${ISD_SHARED_ASSETS}"
    ISD_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    ISD_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST
    PROPERTIES ${properties})
endfunction()

add_subdirectory(core)
add_subdirectory(io)
add_subdirectory(sh)
add_subdirectory(content)
add_subdirectory(scene)
add_subdirectory(fuzz)
if(ISD_WITH_VULKAN)
  add_subdirectory(robustness)
endif()
if(ISD_WITH_VULKAN)
  add_subdirectory(render)
  add_subdirectory(image)
endif()
if(ISD_WITH_VIEWER)
  add_subdirectory(view)
endif()

# CI's smoke run of the benchmark (bench/benchmark.py --quick, < 1 minute here): it renders the
# default scene with a few methods and checks that the SSAA ladder converges and ISD beats the
# plain lookup. Debian's python3 (numpy, matplotlib) is used; FLIP needs the PyPI package and is
# skipped without it.
if(ISD_WITH_VULKAN AND EXISTS /usr/bin/python3)
  add_test(NAME BenchmarkQuick COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/bench/benchmark.py --quick)
  set_tests_properties(BenchmarkQuick PROPERTIES TIMEOUT 600 ENVIRONMENT "ISD_VALIDATION=1;ISD_VALIDATION_FATAL=1")
endif()
# The residual pass's series bound (kSeriesError, read from shaders/residual.comp) against exact
# equirect mapping of random footprints; needs only numpy.
if(EXISTS /usr/bin/python3)
  add_test(NAME SeriesBound COMMAND /usr/bin/python3 ${CMAKE_SOURCE_DIR}/bench/series_bound.py --no-blocks --trials 4000)
  set_tests_properties(SeriesBound PROPERTIES TIMEOUT 120)
endif()
