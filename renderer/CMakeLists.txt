# Every .cpp here belongs to the renderer library (no GL, no ImGui).
file(GLOB TCVOL_RENDERER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tcvol_renderer STATIC ${TCVOL_RENDERER_SOURCES})
target_include_directories(tcvol_renderer PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(tcvol_renderer PUBLIC tcvol_options glm::glm OpenMP::OpenMP_CXX PRIVATE PkgConfig::STB)
