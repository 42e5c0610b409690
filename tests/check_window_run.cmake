# Runs `tcvol view` in an Xvfb window for FRAMES frames of EVENTS; checks the exit status,
# the screenshot, the frame count, a resize and an open in the state file. --sync: each frame
# waits for its render (the open included), so what the script did does not depend on speed.
file(MAKE_DIRECTORY ${OUT})
file(REMOVE ${OUT}/window.png ${OUT}/window.json)
execute_process(
  COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" ${TCVOL} view --size 640x400 --frames ${FRAMES} --sync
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
string(JSON winW GET "${state}" window 0)
string(JSON winH GET "${state}" window 1)
string(JSON viewX1 GET "${state}" widgets view 2)
string(JSON viewY1 GET "${state}" widgets view 3)
if(NOT winW EQUAL 720 OR NOT winH EQUAL 450 OR NOT viewX1 EQUAL 720 OR NOT viewY1 EQUAL 450)
  message(FATAL_ERROR "the scripted resize to 720x450 did not reach the view (window ${winW}x${winH}, view to ${viewX1},${viewY1})")
endif()
if(NOT volume STREQUAL "builtin:spheres")
  message(FATAL_ERROR "the scripted open of builtin:spheres did not happen (volume ${volume})")
endif()
