# bench/plot_budget.py: a small budget.csv gives an SVG with one line per policy; a CSV without
# PSNRs (a --no-reference run), a missing file, a CSV of another kind and a non-number fail with
# a one-line message and write nothing.
# Run as: cmake -DPYTHON=... -DSCRIPT=... -DWORK=... -P check_plot_budget.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(head "volume,path,policy,budget_ms,frames,within_1.1,median_ms,p99_ms,mean_level,levels,mean_downsample,mean_psnr,psnr_frames,refine_to_final_ms,refine_to_50db_ms,refine_frames,final_psnr,threads,load_avg")
file(WRITE ${WORK}/budget.csv "${head}
/d/ch2.nii.gz,orbit.path,controller,10,72,0.98,7,11,2.4,\"2:41 3:31\",2.5,35.1,12,83,74,14,41.9,2,0.7
/d/ch2.nii.gz,orbit.path,controller,50,72,1,35,45,0.1,\"0:66 1:6\",1.2,40.3,12,58,50,4,41.9,2,0.7
/d/ch2.nii.gz,orbit.path,vtk-isd,10,72,0.83,10,56,0,\"0:72\",5.6,32.2,12,-1,-1,0,-1,2,0.7
/d/ch2.nii.gz,orbit.path,vtk-isd,50,72,0.86,50,65,0,\"0:72\",1.2,40.8,12,-1,-1,0,-1,2,0.7
")
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${WORK}/budget.csv ${WORK}/budget.svg RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "plot_budget.py failed (${rc}): ${err}")
endif()
file(READ ${WORK}/budget.svg svg)
string(REGEX MATCHALL "<path " paths "${svg}")
list(LENGTH paths n)
if(NOT n EQUAL 2)
  message(FATAL_ERROR "expected 2 policy lines, found ${n}")
endif()
if(NOT svg MATCHES "ch2, orbit path" OR NOT svg MATCHES ">98%<")
  message(FATAL_ERROR "the panel title or the within-budget labels are missing")
endif()
file(WRITE ${WORK}/none.csv "${head}
/d/ch2.nii.gz,orbit.path,controller,10,72,0.98,7,11,2.4,\"2:41\",2.5,-1,0,83,74,14,-1,2,0.7
")
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${WORK}/none.csv ${WORK}/none.svg RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0 OR EXISTS ${WORK}/none.svg OR NOT err MATCHES "no rows with a PSNR")
  message(FATAL_ERROR "a CSV without PSNRs must fail with a message and no SVG (rc ${rc}: ${err})")
endif()
foreach(bad missing other nan)
  if(bad STREQUAL "other")
    file(WRITE ${WORK}/${bad}.csv "a,b\n1,2\n")
  elseif(bad STREQUAL "nan")
    file(WRITE ${WORK}/${bad}.csv "${head}\n/d/ch2.nii.gz,orbit.path,controller,ten,72,0.98,7,11,2.4,x,2.5,35,12,83,74,14,41.9,2,0.7\n")
  endif()
  execute_process(COMMAND ${PYTHON} ${SCRIPT} ${WORK}/${bad}.csv ${WORK}/${bad}.svg RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(rc EQUAL 0 OR EXISTS ${WORK}/${bad}.svg OR err MATCHES "Traceback" OR NOT err MATCHES "${bad}.csv")
    message(FATAL_ERROR "bad input '${bad}' must fail with a message naming the file and no SVG (rc ${rc}: ${err})")
  endif()
endforeach()
