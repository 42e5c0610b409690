# tcvol render --budget under mpirun (docs/parallel-ranks.md, "The time budget on ranks"): the
# ranks agree on one plan a frame, so every rank renders the same level in every frame; the
# stats JSON has each rank's level and time, the compositing time and the agreed plan's
# prediction, each rank's prediction of its own render (refitted to the frames it rendered).
# A state, not a time: which level is chosen depends on the machine's speed, that
# all ranks chose the same one does not.
# -DTCVOL=... -DMPIRUN=... -DNP=... -DWORK=...
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
foreach(budget 5 60)
  execute_process(COMMAND ${MPIRUN} -np ${NP} ${TCVOL} render -v builtin:phantom --size 64x64 --threads 1 --shading
                          --budget ${budget} --frames 4 --orbit 20 --stats ${WORK}/b${budget}.json --out ${WORK}/b${budget}.png
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "budget ${budget} on ${NP} ranks failed (${rc}): ${out} ${err}")
  endif()
  file(READ ${WORK}/b${budget}.json j)
  string(JSON nframes LENGTH "${j}" frames)
  if(NOT nframes EQUAL 4)
    message(SEND_ERROR "budget ${budget}: ${nframes} frames in the stats, not 4")
  endif()
  math(EXPR lastFrame "${nframes} - 1")
  math(EXPR lastRank "${NP} - 1")
  set(levels "")
  foreach(f RANGE ${lastFrame})
    string(JSON n LENGTH "${j}" frames ${f} rank_level)
    string(JSON nms LENGTH "${j}" frames ${f} rank_ms)
    string(JSON cms GET "${j}" frames ${f} composite_ms)
    string(JSON plan GET "${j}" frames ${f} plan_ms)
    string(JSON npred LENGTH "${j}" frames ${f} rank_predicted_ms)
    if(NOT npred EQUAL NP)
      message(SEND_ERROR "budget ${budget} frame ${f}: rank_predicted_ms of ${npred}")
    endif()
    if(NOT n EQUAL NP OR NOT nms EQUAL NP OR cms LESS 0 OR NOT plan GREATER 0)
      message(SEND_ERROR "budget ${budget} frame ${f}: rank_level of ${n}, rank_ms of ${nms}, composite_ms ${cms}, plan_ms ${plan}")
    endif()
    string(JSON l0 GET "${j}" frames ${f} rank_level 0)
    foreach(r RANGE ${lastRank})
      string(JSON l GET "${j}" frames ${f} rank_level ${r})
      if(NOT l EQUAL l0)
        message(SEND_ERROR "budget ${budget} frame ${f}: rank ${r} rendered level ${l}, rank 0 level ${l0}")
      endif()
    endforeach()
    list(APPEND levels ${l0})
  endforeach()
  # Each rank prepared its own part's levels (lod/lod_part.h), not the whole volume, and its
  # cost model learnt from every frame rendered (the model's own count of observations since
  # the calibration).
  foreach(r RANGE ${lastRank})
    string(JSON read GET "${j}" parts ${r} read)
    string(JSON seen GET "${j}" parts ${r} model_observations)
    if(read STREQUAL "whole" OR NOT seen EQUAL nframes)
      message(SEND_ERROR "budget ${budget}: rank ${r} read '${read}', its cost model observed ${seen} of ${nframes} frames")
    endif()
  endforeach()
  message(STATUS "budget ${budget} ms on ${NP} ranks: levels ${levels}")
endforeach()
