# Tests of src/render that need no GPU (the derived-data cache, the interior-mirror masks, the
# residual pass's detail levels, the generated ISD source's operation count).
isd_add_test(isd_render_cache_test SOURCES derived_cache_test.cpp LIBS isd_render isd_content)
isd_add_test(isd_interior_mask_test SOURCES interior_mask_test.cpp LIBS isd_render)
isd_add_test(isd_residual_detail_test SOURCES residual_detail_test.cpp LIBS isd_render)
isd_add_test(isd_shader_source_test SOURCES isd_shader_source_test.cpp LIBS isd_render)
