isd_add_test(test_io SOURCES envmap_io_test.cpp image_write_test.cpp shared_envmaps_test.cpp LIBS isd_io OpenEXR::OpenEXR)
