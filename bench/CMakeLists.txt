# The speed-against-error benchmark (`tcvol bench`) and the budget bench's runs
# (`tcvol bench-budget`) as a library linked into tcvol_app, and the bench-only peers: tcvol-peer-volpack (when Debian's libvolpack1-dev is installed) and
# bench/vtk_peer.py (run by the bench when python3 with VTK is available).
add_library(tcvol_bench STATIC
  bench_config.cpp
  bench_runner.cpp
  budget_bench.cpp
  needed_samples.cpp
  sample_floor.cpp
  orbit.cpp
  pareto.cpp
  peers.cpp
  reference_cache.cpp
  report.cpp)
tcvol_layer_headers(tcvol_bench bench)
# The floor kernels' 32-byte vectors never cross a call (bench/sample_floor.cpp).
set_source_files_properties(sample_floor.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
target_link_libraries(tcvol_bench PUBLIC tcvol_lod tcvol_io tcvol_renderer nlohmann_json::nlohmann_json)
target_compile_definitions(tcvol_bench PRIVATE
  TCVOL_BENCH_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  TCVOL_BENCH_CACHE_DIR="${CMAKE_BINARY_DIR}/bench-cache")

find_path(TCVOL_VOLPACK_INCLUDE_DIR volpack.h)
find_library(TCVOL_VOLPACK_LIBRARY NAMES libvolpack.a volpack)
if(TCVOL_VOLPACK_INCLUDE_DIR AND TCVOL_VOLPACK_LIBRARY)
  message(STATUS "VolPack peer: ${TCVOL_VOLPACK_LIBRARY}")
  # The glue (our scene -> VolPack) as its own library, shared by the peer and the tests.
  add_library(tcvol_volpack STATIC volpack_renderer.cpp)
  tcvol_layer_headers(tcvol_volpack bench)
  target_include_directories(tcvol_volpack SYSTEM PUBLIC ${TCVOL_VOLPACK_INCLUDE_DIR})
  target_link_libraries(tcvol_volpack PUBLIC tcvol_renderer ${TCVOL_VOLPACK_LIBRARY} m)
  add_executable(tcvol-peer-volpack peer_volpack_main.cpp)
  target_link_libraries(tcvol-peer-volpack PRIVATE tcvol_volpack tcvol_bench CLI11::CLI11)
  target_compile_definitions(tcvol_bench PRIVATE TCVOL_PEER_VOLPACK="$<TARGET_FILE:tcvol-peer-volpack>")
else()
  message(STATUS "VolPack peer: not found (install libvolpack1-dev); tcvol bench --peers skips it")
endif()
