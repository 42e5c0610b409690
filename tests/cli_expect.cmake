# Shared by the CLI test scripts: run tcvol with ARGN and require a non-zero exit status (not
# a signal) with an error message on stderr; the status and message are printed.
function(tcvol_expect_failure name)
  execute_process(COMMAND ${TCVOL} ${ARGN} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(rc EQUAL 0 OR NOT rc MATCHES "^[0-9]+$" OR rc GREATER 125)
    message(SEND_ERROR "${name}: expected a non-zero exit status, got '${rc}': ${err}")
  elseif(NOT err MATCHES "error")
    message(SEND_ERROR "${name}: no error message on stderr: '${err}'")
  else()
    string(STRIP "${err}" err)
    message(STATUS "${name}: exit ${rc}: ${err}")
  endif()
endfunction()
