# The layering check must fail on tests/layering_fixture, which holds one upward include
# (lod -> view), one relative upward include (io -> ../ui) and a GLFW include in view, and
# name each of them; the fixture's allowed include (io -> renderer) must not be reported.
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${FIXTURE} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message(STATUS "${out}${err}")
if(NOT rc EQUAL 1)
  message(FATAL_ERROR "check_layering.py exited ${rc} on the fixture, expected 1")
endif()
foreach(expected "lod/upward.h:3: lod includes 'view/scene.h'" "io/relative.h:3: io includes '../ui/panel.h'"
                 "view/uses_gl.h:3: view includes 'GLFW/glfw3.h'")
  string(FIND "${out}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the fixture's violation \"${expected}\" was not reported")
  endif()
endforeach()
string(FIND "${out}" "io/fine.h" at)
if(NOT at EQUAL -1)
  message(FATAL_ERROR "the allowed include io/fine.h was reported")
endif()
