# The renderers and what they share (no GL, no ImGui): boundary cells, projection,
# traversal, the reference renderer, images and metrics.
add_library(tcvol_renderer STATIC
  atomic_file.cpp
  boundary_cells.cpp
  byte_buffer.cpp
  camera.cpp
  clip_region.cpp
  empty_distance.cpp
  fast_renderer.cpp
  frame_renderer.cpp
  grid.cpp
  huge_pages.cpp
  image.cpp
  input_file.cpp
  memory_budget.cpp
  metrics.cpp
  memory_report.cpp
  process_memory.cpp
  projection.cpp
  quantile.cpp
  ray_packet.cpp
  reference_renderer.cpp
  settings.cpp
  preintegration.cpp
  transfer_function.cpp
  traversal.cpp
  volume.cpp
  work_stealing.cpp)
tcvol_layer_headers(tcvol_renderer renderer)
# File by file: the sample kernels' code (and so the benchmarks) must not depend on which
# files a unity batch happens to put together.
set_target_properties(tcvol_renderer PROPERTIES UNITY_BUILD OFF)
# The packet kernel's 32-byte vectors never cross a call (renderer/ray_packet.cpp).
set_source_files_properties(ray_packet.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
target_link_libraries(tcvol_renderer PUBLIC tcvol_options glm::glm OpenMP::OpenMP_CXX PRIVATE PkgConfig::STB)
