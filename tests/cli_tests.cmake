# CLI-level tests: exit codes, messages, no output files on failure, NaN voxels.
add_test(NAME cli.bad_input
         COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-bad-input
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bad_input.cmake)
add_test(NAME cli.render_writes_outputs
         COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-render
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_render.cmake)
add_test(NAME cli.bench
         COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-bench
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bench.cmake)
add_test(NAME cli.lod_budget
         COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-lod
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_lod.cmake)
add_test(NAME cli.formats
         COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-formats
                 -DVIEW=$<TARGET_EXISTS:tcvol_ui> -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_formats.cmake)
set_tests_properties(cli.formats PROPERTIES ENVIRONMENT XDG_STATE_HOME=${CMAKE_BINARY_DIR}/test-output/xdg-state)
