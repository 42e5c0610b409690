# File formats: volumes, built-in datasets, camera paths, the JSON form of settings and stats.
find_package(ZLIB REQUIRED)

# teem (NRRD) and niftilib (NIfTI-1). Found by hand: Debian's NIFTI CMake config names a
# library file that is not installed (/usr/lib/libznz.so.3.0.0), and teem ships none.
find_path(TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
find_library(TEEM_LIBRARY teem REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTIIO_LIBRARY niftiio REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)

add_library(tcvol_io STATIC
  builtin_datasets.cpp
  camera_path.cpp
  den_format.cpp
  den_reader.cpp
  file_util.cpp
  nifti_reader.cpp
  nrrd_reader.cpp
  raw_reader.cpp
  settings_json.cpp
  teem_util.cpp
  volume_info.cpp
  volume_io.cpp
  volume_writers.cpp)
tcvol_layer_headers(tcvol_io io)
target_include_directories(tcvol_io PRIVATE ${TEEM_INCLUDE_DIR} ${NIFTI_INCLUDE_DIR})
# znzlib.h lays out its file struct by HAVE_ZLIB: match the library, which is built with zlib.
target_compile_definitions(tcvol_io PRIVATE HAVE_ZLIB=1)
target_link_libraries(tcvol_io PUBLIC tcvol_renderer nlohmann_json::nlohmann_json
  PRIVATE ${TEEM_LIBRARY} ${NIFTIIO_LIBRARY} ${ZNZ_LIBRARY} ZLIB::ZLIB)
