# tcvol render under mpirun (docs/parallel-ranks.md): with NP ranks, the composited image of
# each case against the single-process image (tcvol compare): bit for bit with one rank; with
# several, >= 60 dB PSNR without early ray termination (--ert 1: the same samples, only the
# blend's rounding differs), and with it (the default: each part stops its rays on its own)
# no pixel off by more than (1 - ert) times the largest colour, the bound of docs/parallel-ranks.md "Accuracy".
# Cases: two built-ins, oblique and axis-aligned views, shaded and not, fast and brute, a
# crop box of the user's (intersected with each rank's part).
# -DTCVOL=... -DMPIRUN=... -DNP=... -DWORK=...
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/cli_ranks_compare.cmake)
set(cases
  "spheres_oblique|-v builtin:spheres --azimuth 30 --elevation 20"
  "spheres_shaded_no_ert|-v builtin:spheres --azimuth 200 --elevation -35 --shading --ert 1"
  "ml_axis_shaded|-v builtin:marschner-lobb --azimuth 90 --elevation 0 --shading"
  "ml_oblique_shaded|-v builtin:marschner-lobb --azimuth 135 --elevation 45 --shading"
  "spheres_user_crop_no_ert|-v builtin:spheres --azimuth 30 --elevation 20 --ert 1 --crop 0.1:0.9,0:0.5,0.2:1"
  "ml_below_brute_no_ert|-v builtin:marschner-lobb --azimuth -70 --elevation -80 --mode brute --ert 1")
set(common --size 40x32 --threads 1)
foreach(c ${cases})
  ranks_case("${c}")
  ranks_render_compare(${name} ${parts} ${common})
  set(bitwise "")
  if(same)
    set(bitwise " (bit for bit)")
  endif()
  message(STATUS "${name} on ${NP} ranks: ${cmp}${bitwise}")
  if(NP EQUAL 1 AND NOT same)
    message(SEND_ERROR "${name}: one rank must give the single-process image bit for bit")
  endif()
  ranks_expect_accuracy()
  if(NOT args MATCHES "--ert 1")
    # The composite lies between the single-process image and the image without early
    # termination (docs/parallel-ranks.md, "Accuracy"): it is off the single process by at
    # most the single process's own early-termination error, and nearer the image without it.
    execute_process(COMMAND ${TCVOL} render ${parts} ${common} --ert 1 --pfm ${WORK}/${name}.exact.pfm
                    RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${name}: single-process render without early termination failed (${rc}): ${err}")
    endif()
    set(rs_rmse "${rmse}")
    set(rs_max "${maxerr}")
    foreach(pair "exact|single" "ranks|exact" "single|exact")
      string(REPLACE "|" ";" pair "${pair}")
      list(GET pair 0 a)
      list(GET pair 1 b)
      execute_process(COMMAND ${TCVOL} compare ${WORK}/${name}.${a}.pfm ${WORK}/${name}.${b}.pfm
                      OUTPUT_VARIABLE pc RESULT_VARIABLE rc)
      if(NOT rc EQUAL 0 OR NOT pc MATCHES "rmse ([0-9.e+-]+) psnr ([0-9.]+|inf) dB max ([0-9.e+-]+)")
        message(FATAL_ERROR "${name}: compare ${a} ${b} failed: ${pc}")
      endif()
      set(${a}_${b}_rmse ${CMAKE_MATCH_1})
      set(${a}_${b}_max ${CMAKE_MATCH_3})
    endforeach()
    message(STATUS "${name}: single process against no early termination: rmse ${exact_single_rmse} max ${exact_single_max}; "
                   "ranks against it: rmse ${ranks_exact_rmse}")
    # (Differences below 1e-6 are the blend's float rounding, as in the cases without early
    # termination: C1 + (1 - A1) C2 instead of one running sum.)
    if((rs_max GREATER 1e-6 AND rs_max GREATER exact_single_max) OR (rs_rmse GREATER 1e-6 AND rs_rmse GREATER exact_single_rmse)
       OR (ranks_exact_rmse GREATER 1e-6 AND ranks_exact_rmse GREATER single_exact_rmse))
      message(SEND_ERROR "${name} on ${NP} ranks: off the single process by rmse ${rs_rmse} max ${rs_max}, more than its "
                         "early termination changes (rmse ${exact_single_rmse} max ${exact_single_max}), or further from "
                         "the image without it (rmse ${ranks_exact_rmse} > ${single_exact_rmse})")
    endif()
  endif()
  # The stats JSON says how many ranks, each rank's time and the compositing time.
  file(READ ${WORK}/${name}.json j)
  string(JSON ranks GET "${j}" ranks)
  string(JSON nrank LENGTH "${j}" frames 0 rank_ms)
  string(JSON cms GET "${j}" frames 0 composite_ms)
  if(NOT ranks EQUAL NP OR NOT nrank EQUAL NP OR cms LESS 0)
    message(SEND_ERROR "${name}: stats JSON ranks ${ranks}, rank_ms of ${nrank}, composite_ms ${cms}")
  endif()
endforeach()
