# libFuzzer targets, one a parser (TCVOL_FUZZ=ON with clang; scripts/fuzz.sh builds and runs
# them). The seed corpus of each is corpus/<target>/.
set(TCVOL_FUZZ_TARGETS nrrd nifti nifti_gz den raw pfm tf events camera_path state)
foreach(t ${TCVOL_FUZZ_TARGETS})
  add_executable(fuzz_${t} fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t} PRIVATE tcvol_view)
  target_include_directories(fuzz_${t} PRIVATE ${CMAKE_SOURCE_DIR})
  target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
endforeach()
