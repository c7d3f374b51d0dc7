isd_add_test(test_scene
  SOURCES gltf_loader_test.cpp gltf_bad_input_test.cpp gltf_path_safety_test.cpp shared_scenes_test.cpp frame_camera_test.cpp
  LIBS isd_scene isd_io nlohmann_json::nlohmann_json)
