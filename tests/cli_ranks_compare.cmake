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

# A case "NAME|ARGS": sets name, args (the string) and parts (the argument list).
macro(ranks_case c)
  string(FIND "${c}" "|" bar)
  string(SUBSTRING "${c}" 0 ${bar} name)
  math(EXPR bar "${bar} + 1")
  string(SUBSTRING "${c}" ${bar} -1 args)
  separate_arguments(parts UNIX_COMMAND "${args}")
endmacro()

# The accuracy of docs/parallel-ranks.md "Accuracy" after ranks_render_compare: >= 60 dB
# without early termination (--ert 1 in args), else no pixel off by more than (1 - ert) times
# the largest shaded colour, 1.2 (diffuse <= 1 plus specular 0.2).
macro(ranks_expect_accuracy)
  if(args MATCHES "--ert 1")
    if(NOT psnr STREQUAL "inf" AND psnr LESS 60)
      message(SEND_ERROR "${name}: ${psnr} dB on ${NP} ranks, below 60 dB")
    endif()
  elseif(maxerr GREATER 0.012)
    message(SEND_ERROR "${name}: max error ${maxerr} on ${NP} ranks, above (1 - ert) 1.2 = 0.012")
  endif()
endmacro()
