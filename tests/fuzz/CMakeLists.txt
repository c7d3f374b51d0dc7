# Fuzzing (docs/robustness.md): the parsers behind names (fuzz_parsers), the project-made seed
# corpus (fuzz_seeds, written by isd_make_fuzz_seeds) and, in every build, the replay of kept
# crashing inputs (tests/fuzz/regressions/) as a normal test. With ISD_FUZZ=ON (clang) one
# libFuzzer binary per target: fuzz_gltf, fuzz_glb, fuzz_exr, fuzz_hdr, fuzz_sh_coeffs,
# fuzz_table_cache; scripts/fuzz.sh runs them.
add_library(isd_fuzz_parsers STATIC fuzz_parsers.cpp fuzz_seeds.cpp)
target_include_directories(isd_fuzz_parsers PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(isd_fuzz_parsers PUBLIC isd_scene isd_io isd_sh_cli isd_content OpenEXR::OpenEXR
                      nlohmann_json::nlohmann_json)

add_executable(isd_make_fuzz_seeds make_fuzz_seeds.cpp)
target_link_libraries(isd_make_fuzz_seeds PRIVATE isd_fuzz_parsers)

isd_add_test(test_fuzz_regressions SOURCES fuzz_regressions_test.cpp LIBS isd_fuzz_parsers)

if(ISD_FUZZ)
  foreach(target gltf glb exr hdr sh_coeffs table_cache)
    add_executable(fuzz_${target} fuzz_target_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE ISD_FUZZ_TARGET="${target}")
    target_link_libraries(fuzz_${target} PRIVATE isd_fuzz_parsers)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()
