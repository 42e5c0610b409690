# Runs `tcvol view` in an Xvfb window for FRAMES frames of EVENTS; checks the exit status,
# the screenshot and the frame count in the state file.
file(MAKE_DIRECTORY ${OUT})
file(REMOVE ${OUT}/window.png ${OUT}/window.json)
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${TCVOL} view --size 640x400 --frames ${FRAMES}
          --events ${EVENTS} --screenshot ${OUT}/window.png --state ${OUT}/window.json
  WORKING_DIRECTORY ${OUT}
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "tcvol view in Xvfb exited with ${rc}")
endif()
if(NOT EXISTS ${OUT}/window.png)
  message(FATAL_ERROR "no screenshot ${OUT}/window.png")
endif()
file(READ ${OUT}/window.json state)
string(JSON frames GET "${state}" frames)
string(JSON volume GET "${state}" volume)
if(NOT frames EQUAL ${FRAMES})
  message(FATAL_ERROR "ran ${frames} frames, expected ${FRAMES}")
endif()
if(NOT volume STREQUAL "builtin:spheres")
  message(FATAL_ERROR "the scripted open of builtin:spheres did not happen (volume ${volume})")
endif()
