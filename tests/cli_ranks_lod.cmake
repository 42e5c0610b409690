# Levels of detail on ranks (docs/parallel-ranks.md, "Levels of detail on ranks"): each rank
# reads the level-0 voxels its part's levels need (lod/lod_part.h) and builds its own levels,
# parts of the whole volume's levels; --level L on NP ranks against one process at --level
# L: >= 60 dB without early termination, the early-termination bound with it; and every rank
# held a part, not the whole volume (stats JSON: read, voxels_lo / voxels_hi): --level L
# reads what the filters of levels 0 .. L reach.
# -DTCVOL=... -DMPIRUN=... -DNP=... -DWORK=...
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/cli_ranks_compare.cmake)
set(cases
  "ml_level2_shaded_no_ert|-v builtin:marschner-lobb --level 2 --azimuth 135 --elevation 45 --shading --ert 1"
  "phantom_level6_no_ert|-v builtin:phantom --level 6 --azimuth 30 --elevation 20 --ert 1"
  "spheres_level4_shaded|-v builtin:spheres --level 4 --azimuth 200 --elevation -35 --shading")
foreach(c ${cases})
  ranks_case("${c}")
  ranks_render_compare(${name} ${parts} --size 40x32 --threads 1)
  message(STATUS "${name} on ${NP} ranks: ${cmp}")
  ranks_expect_accuracy()
  file(READ ${WORK}/${name}.json j)
  string(JSON dz GET "${j}" dims 2)
  math(EXPR lastRank "${NP} - 1")
  set(held 0)
  foreach(r RANGE ${lastRank})
    string(JSON read GET "${j}" parts ${r} read)
    if(read STREQUAL "whole")
      message(SEND_ERROR "${name}: rank ${r} prepared the whole volume, not its part")
    endif()
    string(JSON lo GET "${j}" parts ${r} voxels_lo 2)
    string(JSON hi GET "${j}" parts ${r} voxels_hi 2)
    string(JSON ylo GET "${j}" parts ${r} voxels_lo 1)
    string(JSON yhi GET "${j}" parts ${r} voxels_hi 1)
    math(EXPR nz "${hi} - ${lo}")
    math(EXPR ny "${yhi} - ${ylo}")
    if(nz LESS dz OR ny LESS dz)
      math(EXPR held "${held} + 1")
    endif()
  endforeach()
  # The split cuts z first: with several ranks every rank's box is smaller than the volume.
  if(NP GREATER 1 AND NOT held EQUAL NP)
    message(SEND_ERROR "${name}: only ${held} of ${NP} ranks held less than the whole volume")
  endif()
endforeach()
