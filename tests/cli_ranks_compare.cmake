# Shared by the cli.ranks cases (cli_ranks.cmake, cli_ranks_parts.cmake): renders NAME with
# ARGN on one process (WORK/NAME.single.pfm) and on NP ranks under MPIRUN
# (WORK/NAME.ranks.pfm, stats WORK/NAME.json), compares them (tcvol compare) and sets, in the
# caller's scope: rmse, psnr, maxerr, same (TRUE when the two images are equal bit for bit) and cmp
# (compare's line). A failed run or comparison stops the test.
function(ranks_render_compare name)
  execute_process(COMMAND ${TCVOL} render ${ARGN} --pfm ${WORK}/${name}.single.pfm
                  RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: single-process render failed (${rc}): ${err}")
  endif()
  execute_process(COMMAND ${MPIRUN} -np ${NP} ${TCVOL} render ${ARGN} --pfm ${WORK}/${name}.ranks.pfm
                          --stats ${WORK}/${name}.json
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${name}: render on ${NP} ranks failed (${rc}): ${out} ${err}")
  endif()
  execute_process(COMMAND ${TCVOL} compare ${WORK}/${name}.ranks.pfm ${WORK}/${name}.single.pfm
                  RESULT_VARIABLE rc OUTPUT_VARIABLE cmp ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR NOT cmp MATCHES "rmse ([0-9.e+-]+) psnr ([0-9.]+|inf) dB max ([0-9.e+-]+)")
    message(FATAL_ERROR "${name}: compare failed (${rc}): ${cmp} ${err}")
  endif()
  set(rmse ${CMAKE_MATCH_1} PARENT_SCOPE)
  set(psnr ${CMAKE_MATCH_2} PARENT_SCOPE)
  set(maxerr ${CMAKE_MATCH_3} PARENT_SCOPE)
  string(STRIP "${cmp}" cmp)
  set(cmp "${cmp}" PARENT_SCOPE)
  file(SHA256 ${WORK}/${name}.single.pfm a)
  file(SHA256 ${WORK}/${name}.ranks.pfm b)
  if(a STREQUAL b)
    set(same TRUE PARENT_SCOPE)
  else()
    set(same FALSE PARENT_SCOPE)
  endif()
endfunction()
