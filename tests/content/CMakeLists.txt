# The make-assets command is compiled in directly (with the argument parser it uses), so it is
# tested without building the whole `isd` executable.
isd_add_test(test_content
  SOURCES default_envmap_test.cpp default_scene_test.cpp make_assets_test.cpp
          ${CMAKE_SOURCE_DIR}/src/app/cmd_make_assets.cpp ${CMAKE_SOURCE_DIR}/src/app/args.cpp
  LIBS isd_content isd_io nlohmann_json::nlohmann_json)
if(TARGET isd_scene)
  target_sources(test_content PRIVATE default_scene_loads_test.cpp)
  target_link_libraries(test_content PRIVATE isd_scene)
endif()
