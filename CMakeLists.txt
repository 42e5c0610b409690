cmake_minimum_required(VERSION 3.25)
project(tcvol VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TCVOL_SANITIZE "Build with AddressSanitizer and UBSan" OFF)
option(TCVOL_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TCVOL_BUILD_UI "Build the GLFW/ImGui viewer and the OSMesa headless path" ON)
option(TCVOL_NATIVE "Tune for this machine's CPU (-march=native)" OFF)
# Sort-last rendering on MPI ranks, composited by IceT (docs/parallel-ranks.md): ON when MPI
# and IceT (Debian's paraview-dev ships it) are found; OFF builds everything else.
option(TCVOL_MPI "Build tcvol render under mpirun (needs MPI and IceT)" ON)
option(TCVOL_FUZZ "Build the libFuzzer targets of tests/fuzz (needs clang; implies ASan + UBSan)" OFF)
# Unity build: CMake compiles the sources of a target in batches of 8 as one translation
# unit, so the heavy headers (GoogleTest, CLI11, nlohmann/json, glm) are parsed and their
# inline code generated once a batch instead of once a file: about a third of the compile
# time of a full build (docs/status.md, "CI time"). The renderer's hot kernels and the viewer
# (its GL entry-point macros) are compiled file by file (their CMakeLists turn it off).
option(TCVOL_UNITY_BUILD "Compile each target's sources in batches (faster full builds)" ON)
set(CMAKE_UNITY_BUILD ${TCVOL_UNITY_BUILD})
set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)

# Warnings and fixed floating-point behaviour, shared by every target of ours.
add_library(tcvol_options INTERFACE)
target_compile_options(tcvol_options INTERFACE
  -Wall -Wextra -Wno-unused-parameter
  -fno-fast-math -ffp-contract=off)
if(TCVOL_NATIVE)
  target_compile_options(tcvol_options INTERFACE -march=native)
endif()
if(TCVOL_SANITIZE)
  target_compile_options(tcvol_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(tcvol_options INTERFACE -fsanitize=address,undefined)
endif()
if(TCVOL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TCVOL_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang; scripts/fuzz.sh)")
  endif()
  # Every library instrumented for coverage; only the fuzz targets link libFuzzer's main.
  target_compile_options(tcvol_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                 -fno-sanitize-recover=undefined)
  target_link_options(tcvol_options INTERFACE -fsanitize=address,undefined)
endif()
target_compile_definitions(tcvol_options INTERFACE
  TCVOL_ASSET_DIR="${CMAKE_CURRENT_SOURCE_DIR}/assets")
if(TCVOL_SANITIZE OR TCVOL_FUZZ)
  # One name for "built with AddressSanitizer" under GCC and clang (GCC's __SANITIZE_ADDRESS__
  # is not defined by clang 14): skips the checks ASan's own memory makes meaningless.
  target_compile_definitions(tcvol_options INTERFACE TCVOL_SANITIZED=1)
endif()

find_package(OpenMP REQUIRED)
find_package(glm REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(TCVOL_MPI)
  include(${CMAKE_CURRENT_SOURCE_DIR}/parallel/FindIceTMPI.cmake)
endif()

# The layers, each depending only on those before it (docs/architecture.md):
# renderer <- io <- lod <- view <- ui <- app, and bench beside app (renderer, io, lod).
# A layer's headers are reachable only through its library: tcvol_layer_headers() gives the
# library one include directory holding a single link, named after the layer, to its source
# folder, so `#include "view/x.h"` compiles only in a target that links tcvol_view. The
# ctest `Layering` (tests/check_layering.py) checks every #include line as well.
function(tcvol_layer_include_dir layer out)
  set(dir ${CMAKE_BINARY_DIR}/layers/${layer})
  if(NOT EXISTS ${dir}/${layer})
    file(MAKE_DIRECTORY ${dir})
    file(CREATE_LINK ${CMAKE_SOURCE_DIR}/${layer} ${dir}/${layer} SYMBOLIC)
  endif()
  set(${out} ${dir} PARENT_SCOPE)
endfunction()
function(tcvol_layer_headers target layer)
  tcvol_layer_include_dir(${layer} dir)
  target_include_directories(${target} PUBLIC ${dir})
endfunction()

add_subdirectory(renderer)
add_subdirectory(io)
add_subdirectory(lod)
add_subdirectory(view)
if(TCVOL_BUILD_UI)
  add_subdirectory(ui)
endif()
add_subdirectory(bench)
add_subdirectory(parallel)
add_subdirectory(app)

if(TCVOL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TCVOL_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
