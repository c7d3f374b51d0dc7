isd_add_test(isd_image_tests VULKAN
  SOURCES render_fixture.cpp render_oracle_test.cpp shared_assets_test.cpp cli_errors_test.cpp curvature_test.cpp isd_accuracy_test.cpp isd_vs_reference_test.cpp adaptive_isd_test.cpp hybrid_test.cpp fxaa_test.cpp cubemap_test.cpp timestamps_test.cpp fma_shader_test.cpp
  LIBS isd_render isd_io isd_content isd_app_render)
add_dependencies(isd_image_tests isd)
