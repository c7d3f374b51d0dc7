# Tests of the ISD math core (src/sh) and its command-line layer (src/sh_cli).
isd_add_test(isd_sh_eval_test SOURCES sh_eval_test.cpp LIBS isd_sh)
isd_add_test(isd_sh_projection_test SOURCES sh_projection_test.cpp LIBS isd_sh)
isd_add_test(isd_sh_kernel_test SOURCES kernel_test.cpp LIBS isd_sh)
isd_add_test(isd_sh_directions_test SOURCES directions_test.cpp LIBS isd_sh)
isd_add_test(isd_sh_isd_test SOURCES isd_test.cpp LIBS isd_sh)
isd_add_test(isd_sh_adaptive_paths_test SOURCES adaptive_paths_test.cpp LIBS isd_sh)
isd_add_test(isd_sh_table_test SOURCES table_test.cpp LIBS isd_sh_cli)
isd_add_test(isd_sh_cli_test SOURCES sh_cli_test.cpp LIBS isd_sh_cli isd_io)
