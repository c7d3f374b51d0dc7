# `isd view` through the real executable. Two ctest entries: the no-display checks always run; the
# window checks need xvfb-run and report SKIPPED (exit 77) where it is missing.
add_executable(isd_view_tests view_test.cpp)
target_link_libraries(isd_view_tests PRIVATE isd_io isd_core GTest::gtest)
target_include_directories(isd_view_tests PRIVATE ${CMAKE_SOURCE_DIR}/src)
target_compile_definitions(isd_view_tests PRIVATE ISD_BINARY_DIR="${CMAKE_BINARY_DIR}")
add_dependencies(isd_view_tests isd)

add_test(NAME ViewNoDisplay COMMAND isd_view_tests --gtest_filter=ViewNoDisplay.*)
add_test(NAME ViewUnderXvfb COMMAND isd_view_tests --require-xvfb --gtest_filter=*ViewUnderXvfb*)
set_tests_properties(ViewNoDisplay ViewUnderXvfb PROPERTIES
  ENVIRONMENT "ISD_VALIDATION=1;ISD_VALIDATION_FATAL=1" TIMEOUT 600 LABELS vulkan)
set_tests_properties(ViewUnderXvfb PROPERTIES SKIP_RETURN_CODE 77)

# The display-free parts (camera, split composition): ordinary unit tests.
isd_add_test(isd_view_logic_tests SOURCES view_logic_test.cpp LIBS isd_view)
