# The viewer's logic without GL: the scene and its options, the tracker, scripted events,
# the histogram and the render worker (a thread driving a LodSession). Unit-tested directly.
find_package(Threads REQUIRED)
add_library(tcvol_view STATIC
  file_listing.cpp
  histogram.cpp
  movie.cpp
  options.cpp
  orientation.cpp
  recent_files.cpp
  render_worker.cpp
  scene.cpp
  session_state.cpp
  tracker.cpp
  undo_history.cpp
  view_events.cpp)
tcvol_layer_headers(tcvol_view view)
target_link_libraries(tcvol_view PUBLIC tcvol_lod tcvol_io tcvol_renderer CLI11::CLI11 nlohmann_json::nlohmann_json Threads::Threads)
