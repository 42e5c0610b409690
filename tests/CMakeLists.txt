# One test binary: every tests/test_*.cpp, each concept's test beside its name.
find_package(GTest REQUIRED)
find_package(ZLIB REQUIRED)
add_executable(tcvol_tests
  test_accelerations.cpp
  test_atomic_file.cpp
  test_bench_config.cpp
  test_bench_runner.cpp
  test_byte_buffer.cpp
  test_budget_bench.cpp
  test_camera.cpp
  test_camera_path.cpp
  test_clip_region.cpp
  test_clock.cpp
  test_compact_storage.cpp
  test_cost_model.cpp
  test_empty_distance.cpp
  test_file_listing.cpp
  test_formats.cpp
  test_frame_renderer.cpp
  test_frame_stats.cpp
  test_histogram.cpp
  test_kd_split.cpp
  test_grid_part.cpp
  test_hostile_input.cpp
  test_hostile_readers.cpp
  test_lod_hierarchy.cpp
  test_lod_part.cpp
  test_lod_renderer.cpp
  test_mip.cpp
  test_movie.cpp
  test_needed_samples.cpp
  test_sample_floor.cpp
  test_open_progress.cpp
  test_orbit.cpp
  test_orientation.cpp
  test_parallel_guard.cpp
  test_parallel_read.cpp
  test_pareto.cpp
  test_peers.cpp
  test_projection.cpp
  test_quality_front.cpp
  test_quantile.cpp
  test_ray_packets.cpp
  test_readers.cpp
  test_volume_part.cpp
  test_recent_files.cpp
  test_reference_cache.cpp
  test_render_accuracy.cpp
  test_render_worker.cpp
  test_report.cpp
  test_sanitizer_defaults.cpp
  test_session_state.cpp
  test_settings.cpp
  test_stability.cpp
  test_time_critical_controller.cpp
  test_preparation.cpp
  test_tracker.cpp
  test_preintegration.cpp
  test_preintegrated_accuracy.cpp
  test_transfer_function.cpp
  test_undo_history.cpp
  test_view_events.cpp
  test_viewer_defaults.cpp
  test_viewer_drop.cpp
  test_viewer_hostile.cpp
  test_viewer_idle.cpp
  test_viewer_still.cpp
  test_viewer_clip.cpp
  test_viewer_preparation.cpp
  test_viewer_screenshots.cpp
  test_volpack_renderer.cpp
  test_volume.cpp
  test_work_stealing.cpp)
target_link_libraries(tcvol_tests PRIVATE tcvol_view tcvol_bench tcvol_parallel GTest::gtest_main ZLIB::ZLIB)
target_include_directories(tcvol_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(tcvol_tests PRIVATE
  TCVOL_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  TCVOL_BINARY="$<TARGET_FILE:tcvol>")
# LeakSanitizer and a dlopened module's thread-locals (tests/test_sanitizer_defaults.cpp).
if(TCVOL_SANITIZE OR TCVOL_FUZZ)
  add_library(tcvol_dynamic_tls_module MODULE dynamic_tls_module.cpp)
  add_dependencies(tcvol_tests tcvol_dynamic_tls_module)
  target_compile_definitions(tcvol_tests PRIVATE TCVOL_DYNAMIC_TLS_MODULE="$<TARGET_FILE:tcvol_dynamic_tls_module>")
endif()
# The VolPack peer's glue is tested when libvolpack1-dev is installed.
if(TARGET tcvol_volpack)
  target_link_libraries(tcvol_tests PRIVATE tcvol_volpack)
  target_compile_definitions(tcvol_tests PRIVATE TCVOL_HAVE_VOLPACK=1)
endif()
include(GoogleTest)
# The viewer keeps its recent files under XDG_STATE_HOME (view/recent_files.h): the tests'
# go to the test output folder, never the user's.
gtest_discover_tests(tcvol_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300
                     ENVIRONMENT XDG_STATE_HOME=${CMAKE_BINARY_DIR}/test-output/xdg-state)
# tcvol render under mpirun (docs/parallel-ranks.md): the compositor and the ranks' failure
# check in a binary of their own, and the CLI on 1 to 4 ranks. --oversubscribe: more ranks
# than cores; the environment lets OpenMPI run as root too (CI containers), ignored otherwise.
# Not in the sanitizer build: OpenMPI's own allocations at exit would fail LeakSanitizer
# there, and the k-d split's unit tests run in tcvol_tests under the sanitizers anyway.
if(TCVOL_MPI AND NOT TCVOL_SANITIZE)
  add_executable(tcvol_mpi_tests test_icet_compositor.cpp)
  target_link_libraries(tcvol_mpi_tests PRIVATE tcvol_parallel GTest::gtest)
  set(TCVOL_MPIRUN ${TCVOL_MPIEXEC} --oversubscribe)
  set(TCVOL_MPI_ENV "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  foreach(np 1 2 3 4)
    add_test(NAME ranks.compositor.np${np} COMMAND ${TCVOL_MPIRUN} -np ${np} $<TARGET_FILE:tcvol_mpi_tests>)
    add_test(NAME cli.ranks.np${np}
             COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> "-DMPIRUN=${TCVOL_MPIRUN}" -DNP=${np}
                     -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-ranks-${np} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_ranks.cmake)
    set_tests_properties(ranks.compositor.np${np} cli.ranks.np${np} PROPERTIES TIMEOUT 120 ENVIRONMENT "${TCVOL_MPI_ENV}")
  endforeach()
  # Files read in parts (cli_ranks_parts.cmake), the budget on ranks (cli_ranks_budget.cmake) and
  # levels of detail built from parts (cli_ranks_lod.cmake).
  foreach(case parts:1 parts:3 budget:2 budget:3 lod:3)
    string(REPLACE ":" ";" case ${case})
    list(GET case 0 kind)
    list(GET case 1 np)
    add_test(NAME cli.ranks.${kind}.np${np}
             COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> "-DMPIRUN=${TCVOL_MPIRUN}" -DNP=${np}
                     -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-ranks-${kind}-${np} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_ranks_${kind}.cmake)
    set_tests_properties(cli.ranks.${kind}.np${np} PROPERTIES TIMEOUT 180 ENVIRONMENT "${TCVOL_MPI_ENV}")
  endforeach()
  add_test(NAME cli.ranks.failures
           COMMAND ${CMAKE_COMMAND} -DTCVOL=$<TARGET_FILE:tcvol> "-DMPIRUN=${TCVOL_MPIRUN}"
                   -DWORK=${CMAKE_BINARY_DIR}/test-output/cli-ranks-failures -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_ranks_failures.cmake)
  set_tests_properties(cli.ranks.failures PROPERTIES TIMEOUT 120 ENVIRONMENT "${TCVOL_MPI_ENV}")
endif()
# CLI-level tests (exit codes, no output file on failure) live in tests/cli_tests.cmake.
include(${CMAKE_CURRENT_SOURCE_DIR}/cli_tests.cmake OPTIONAL)
# The viewer's screenshot tests run `tcvol view --headless`; the window test needs xvfb-run.
if(TARGET tcvol_ui)
  target_compile_definitions(tcvol_tests PRIVATE TCVOL_HAVE_UI=1)
  add_dependencies(tcvol_tests tcvol)
  include(${CMAKE_CURRENT_SOURCE_DIR}/viewer_tests.cmake)
endif()
# The budget bench's plot script (standard-library Python) and the layering check: no
# #include crosses a layer upward (docs/architecture.md); the fixture proves it can fail.
find_program(TCVOL_PYTHON3 python3)
if(TCVOL_PYTHON3)
  add_test(NAME Layering COMMAND ${TCVOL_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py ${CMAKE_SOURCE_DIR})
  add_test(NAME Layering.fails_on_upward_include
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${TCVOL_PYTHON3} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/check_layering.py
                   -DFIXTURE=${CMAKE_CURRENT_SOURCE_DIR}/layering_fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layering_fixture.cmake)
  add_test(NAME bench_plot_budget
           COMMAND ${CMAKE_COMMAND} -DPYTHON=${TCVOL_PYTHON3} -DSCRIPT=${CMAKE_SOURCE_DIR}/bench/plot_budget.py
                   -DWORK=${CMAKE_BINARY_DIR}/test-output/plot-budget -P ${CMAKE_CURRENT_SOURCE_DIR}/check_plot_budget.cmake)
endif()
# The short memory soak (scripts/soak.sh): flat RSS in the headless viewer and in render --budget.
find_program(TCVOL_GNU_TIME time PATHS /usr/bin NO_DEFAULT_PATH)
if(TARGET tcvol_ui AND TCVOL_GNU_TIME AND NOT TCVOL_SANITIZE)  # ASan's quarantine grows by design
  add_test(NAME soak.short COMMAND ${CMAKE_SOURCE_DIR}/scripts/soak.sh 200 100 $<TARGET_FILE:tcvol>)
  set_tests_properties(soak.short PROPERTIES ENVIRONMENT TCVOL_SOAK_DIR=${CMAKE_BINARY_DIR}/test-output/soak TIMEOUT 600)
endif()
