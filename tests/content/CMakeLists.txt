isd_add_test(test_content SOURCES default_envmap_test.cpp default_scene_test.cpp
  LIBS isd_content isd_io nlohmann_json::nlohmann_json)
if(TARGET isd_scene)
  target_sources(test_content PRIVATE default_scene_loads_test.cpp)
  target_link_libraries(test_content PRIVATE isd_scene)
endif()
