# Levels of detail and the time-critical controller.
add_library(tcvol_lod STATIC
  cost_model.cpp
  lod_frames.cpp
  lod_hierarchy.cpp
  lod_part.cpp
  preparation.cpp
  lod_renderer.cpp
  lod_session.cpp
  lod_memory_report.cpp
  quality_front.cpp
  time_critical_controller.cpp)
tcvol_layer_headers(tcvol_lod lod)
target_link_libraries(tcvol_lod PUBLIC tcvol_io tcvol_renderer)
