# The command-line layer of the math core: `isd sh project|reconstruct|directions`, `isd stress`,
# SH coefficient JSON files and the decomposition-table cache file. Linked into the `isd` binary
# (src/app), which also provides app::Args.
add_library(isd_sh_cli STATIC
  cmd_sh.cpp
  coeffs_json.cpp
  direction_generator.cpp
  table_cache.cpp
  cmd_stress.cpp
  stress_report.cpp
  stress_sh_accuracy.cpp
  stress_conditioning.cpp
  stress_projection.cpp
  stress_gibbs.cpp
  stress_isd.cpp
  stress_degenerate.cpp
)
target_link_libraries(isd_sh_cli PUBLIC isd_sh isd_io nlohmann_json::nlohmann_json PRIVATE Threads::Threads)
target_include_directories(isd_sh_cli PUBLIC ${CMAKE_SOURCE_DIR}/src)
