# The same viewer in a real window (GLFW, OpenGL 3.3 core) under xvfb-run: a few hundred
# frames of scripted input, then a clean exit with a screenshot and the state file.
find_program(TCVOL_XVFB_RUN xvfb-run)
if(TCVOL_XVFB_RUN)
  add_test(NAME viewer_window_xvfb
           COMMAND ${CMAKE_COMMAND}
                   -DXVFB_RUN=${TCVOL_XVFB_RUN} -DTCVOL=$<TARGET_FILE:tcvol>
                   -DEVENTS=${CMAKE_SOURCE_DIR}/assets/events/window-smoke.events
                   -DOUT=${CMAKE_BINARY_DIR}/test-output/window -DFRAMES=300
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_window_run.cmake)
  set_tests_properties(viewer_window_xvfb PROPERTIES TIMEOUT 240)
  if(TCVOL_SANITIZE)
    # GLFW with Mesa's GLX leaks ~5 KB in libraries it dlcloses (a bare glfwInit /
    # glfwCreateWindow / glfwTerminate program shows the same), which LeakSanitizer cannot
    # name to suppress; address and UB checks stay on.
    set_tests_properties(viewer_window_xvfb PROPERTIES ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0")
  endif()
else()
  message(STATUS "xvfb-run not found: the viewer's window test is not registered")
endif()
