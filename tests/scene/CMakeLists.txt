isd_add_test(test_scene
  SOURCES shared_scenes_test.cpp
  LIBS isd_scene isd_io nlohmann_json::nlohmann_json)
