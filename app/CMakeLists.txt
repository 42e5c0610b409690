# The tcvol executable: main() and one file per subcommand (app/commands.h).
add_library(tcvol_app STATIC
  bench_command.cpp
  budget_bench_command.cpp
  commands.cpp
  compare_command.cpp
  convert_command.cpp
  info_command.cpp
  movie_command.cpp
  render_command.cpp
  render_ranks.cpp
  view_command.cpp)
tcvol_layer_headers(tcvol_app app)
target_link_libraries(tcvol_app PUBLIC tcvol_parallel tcvol_bench tcvol_view tcvol_lod tcvol_io tcvol_renderer CLI11::CLI11 nlohmann_json::nlohmann_json)
if(TARGET tcvol_ui)
  target_link_libraries(tcvol_app PUBLIC tcvol_ui)
  target_compile_definitions(tcvol_app PRIVATE TCVOL_HAVE_UI=1)
endif()
add_executable(tcvol main.cpp)
target_link_libraries(tcvol PRIVATE tcvol_app)
