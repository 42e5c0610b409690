# File formats: volumes, built-in datasets, camera paths, the JSON form of settings and stats.
find_package(ZLIB REQUIRED)

# teem (NRRD) and niftilib (NIfTI-1). Found by hand: Debian's NIFTI CMake config names a
# library file that is not installed (/usr/lib/libznz.so.3.0.0), and teem ships none.
find_path(TEEM_INCLUDE_DIR teem/nrrd.h REQUIRED)
find_library(TEEM_LIBRARY teem REQUIRED)
find_path(NIFTI_INCLUDE_DIR nifti1_io.h PATH_SUFFIXES nifti REQUIRED)
find_library(NIFTIIO_LIBRARY niftiio REQUIRED)
find_library(ZNZ_LIBRARY znz REQUIRED)

# GDCM (DICOM), found by hand: Debian's GDCMConfig.cmake names tools (gdcmpdf, ...) that the
# -dev package does not install and warns about each. libtiff (TIFF stacks). VTK's IO modules
# (MetaImage through its MetaIO, .vti, NIfTI-2); docs/file-formats.md has what each costs.
find_path(GDCM_INCLUDE_DIR gdcmImageReader.h PATH_SUFFIXES gdcm-3.0 REQUIRED)
find_library(GDCM_MSFF_LIBRARY gdcmMSFF REQUIRED)
find_library(GDCM_DSED_LIBRARY gdcmDSED REQUIRED)
find_library(GDCM_COMMON_LIBRARY gdcmCommon REQUIRED)
find_package(TIFF REQUIRED)
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOImage IOXML metaio)

add_library(tcvol_io STATIC
  builtin_datasets.cpp
  camera_path.cpp
  den_format.cpp
  den_reader.cpp
  dicom_series.cpp
  file_util.cpp
  format_registry.cpp
  metaimage_format.cpp
  nifti_reader.cpp
  nrrd_reader.cpp
  parallel_read.cpp
  placement_io.cpp
  raw_reader.cpp
  settings_json.cpp
  teem_util.cpp
  tiff_format.cpp
  video_writer.cpp
  volume_info.cpp
  volume_io.cpp
  volume_part.cpp
  volume_writers.cpp
  vtk_formats.cpp)
tcvol_layer_headers(tcvol_io io)
target_include_directories(tcvol_io PRIVATE ${TEEM_INCLUDE_DIR} ${NIFTI_INCLUDE_DIR} ${GDCM_INCLUDE_DIR})
# znzlib.h lays out its file struct by HAVE_ZLIB: match the library, which is built with zlib.
target_compile_definitions(tcvol_io PRIVATE HAVE_ZLIB=1)
target_link_libraries(tcvol_io PUBLIC tcvol_renderer nlohmann_json::nlohmann_json
  PRIVATE ${TEEM_LIBRARY} ${NIFTIIO_LIBRARY} ${ZNZ_LIBRARY} ZLIB::ZLIB
          ${GDCM_MSFF_LIBRARY} ${GDCM_DSED_LIBRARY} ${GDCM_COMMON_LIBRARY} TIFF::TIFF
          VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage VTK::IOXML VTK::metaio)
# MP4 movies (io/video_writer.h) through ffmpeg's libraries, when they are installed
# (scripts/install-deps.sh installs them; libvtk9-dev depends on them anyway). They live in
# a loadable module of their own (io/video_module.h), loaded at the first movie: linked
# into tcvol they made every command load about 130 more shared libraries at start.
option(TCVOL_WITH_FFMPEG "Write MP4 movies with libavcodec/libavformat/libswscale when found" ON)
if(TCVOL_WITH_FFMPEG)
  pkg_check_modules(FFMPEG IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
endif()
if(FFMPEG_FOUND)
  add_library(tcvol_video MODULE video_module.cpp)
  set_target_properties(tcvol_video PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib
                                               CXX_VISIBILITY_PRESET hidden)
  target_include_directories(tcvol_video PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_libraries(tcvol_video PRIVATE tcvol_options PkgConfig::FFMPEG)
  target_compile_definitions(tcvol_io PUBLIC TCVOL_HAVE_FFMPEG=1)
  set_source_files_properties(video_writer.cpp PROPERTIES
    COMPILE_DEFINITIONS "TCVOL_VIDEO_MODULE=\"$<TARGET_FILE:tcvol_video>\"")
  # Whatever links tcvol_io can write movies: build the module with it.
  add_dependencies(tcvol_io tcvol_video)
  message(STATUS "tcvol: MP4 movies through ffmpeg's libraries (the module ${CMAKE_BINARY_DIR}/lib/libtcvol_video.so)")
else()
  message(STATUS "tcvol: no ffmpeg libraries: movies are PNG folders only")
endif()
