# Robustness (docs/robustness.md): caches that are corrupt or stale get rebuilt, oversized
# requests fail cleanly against the device-memory budget, and a short soak keeps memory flat.
isd_add_test(isd_robustness_tests VULKAN
  SOURCES cache_rebuild_test.cpp device_memory_test.cpp
  LIBS isd_render isd_io)
add_dependencies(isd_robustness_tests isd)

# The ctest-sized soak (the 500-frame run is `isd soak`, quoted in docs/robustness.md).
add_test(NAME SoakShort COMMAND ${CMAKE_BINARY_DIR}/isd soak --frames 150 --phase-frames 15 --width 64 --height 48
         --rss-slack-mib 40)
set_tests_properties(SoakShort PROPERTIES TIMEOUT 600 ENVIRONMENT "ISD_VALIDATION=1;ISD_VALIDATION_FATAL=1"
                     LABELS vulkan)
