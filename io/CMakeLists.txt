# File formats and built-in datasets.
find_package(ZLIB REQUIRED)
file(GLOB TCVOL_IO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(tcvol_io STATIC ${TCVOL_IO_SOURCES})
target_link_libraries(tcvol_io PUBLIC tcvol_renderer PRIVATE ZLIB::ZLIB)
