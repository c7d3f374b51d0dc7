# Tests of src/render that need no GPU (the derived-data cache).
isd_add_test(isd_render_cache_test SOURCES derived_cache_test.cpp LIBS isd_render isd_content)
