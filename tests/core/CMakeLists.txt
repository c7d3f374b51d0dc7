isd_add_test(test_core SOURCES fma_peak_test.cpp LIBS isd_core)
