# tcvol render under mpirun on files (docs/parallel-ranks.md, "What each rank holds"): each
# rank reads only its part, at offsets for raw, NRRD (raw encoding) and NIfTI files, the
# whole file cropped for gzip; the composited image equals the single-process image of the same file (bit for
# bit on one rank, >= 60 dB without early ray termination on several), and the stats JSON
# says, per rank, how it read and which voxels: on several ranks each holds less than the
# whole, and the parts' voxels cover the whole volume.
# -DTCVOL=... -DMPIRUN=... -DNP=... -DWORK=...
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
include(${CMAKE_CURRENT_LIST_DIR}/cli_ranks_compare.cmake)
foreach(conv "builtin:marschner-lobb|ml.raw" "builtin:phantom:48|ph.raw" "builtin:spheres|sp.nii"
             "builtin:marschner-lobb|ml.nii.gz")
  string(REPLACE "|" ";" conv "${conv}")
  list(GET conv 0 from)
  list(GET conv 1 to)
  execute_process(COMMAND ${TCVOL} convert ${from} ${WORK}/${to} RESULT_VARIABLE rc ERROR_VARIABLE err OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "convert ${from} ${to} failed (${rc}): ${err}")
  endif()
endforeach()
# tcvol writes NRRD gzip-encoded: a detached header for raw data, written here.
file(WRITE ${WORK}/ml.nhdr "NRRD0004\ntype: float\ndimension: 3\nsizes: 41 41 41\nspacings: 1 1 1\nendian: little\nencoding: raw\ndata file: ml.raw\n\n")
# name | volume and its options | view | how every rank reads
set(cases
  "ml_nhdr_f32|-v ${WORK}/ml.nhdr|--azimuth 135 --elevation 45 --shading|offsets"
  "phantom_raw_u8|-v ${WORK}/ph.raw --dims 48x48x48 --type u8|--azimuth 30 --elevation 20 --shading|offsets"
  "spheres_nii_u8|-v ${WORK}/sp.nii|--azimuth 200 --elevation -35|offsets"
  "ml_brute_nii_gz|-v ${WORK}/ml.nii.gz|--azimuth -70 --elevation -80 --mode brute|whole, cropped")
set(common --size 40x32 --threads 1 --ert 1)
foreach(c ${cases})
  string(REPLACE "|" ";" c "${c}")
  list(GET c 0 name)
  list(GET c 1 vol)
  list(GET c 2 view)
  list(GET c 3 how)
  separate_arguments(vol UNIX_COMMAND "${vol}")
  separate_arguments(view UNIX_COMMAND "${view}")
  ranks_render_compare(${name} ${vol} ${view} ${common})
  message(STATUS "${name} on ${NP} ranks: ${cmp}")
  if(NP EQUAL 1 AND NOT same)
    message(SEND_ERROR "${name}: one rank must give the single-process image bit for bit")
  endif()
  if(NOT psnr STREQUAL "inf" AND psnr LESS 60)
    message(SEND_ERROR "${name}: ${psnr} dB on ${NP} ranks, below 60 dB")
  endif()
  # How each rank read, and which voxels.
  file(READ ${WORK}/${name}.json j)
  string(JSON d0 GET "${j}" dims 0)
  string(JSON d1 GET "${j}" dims 1)
  string(JSON d2 GET "${j}" dims 2)
  math(EXPR whole "${d0} * ${d1} * ${d2}")
  set(held 0)
  math(EXPR last "${NP} - 1")
  foreach(r RANGE ${last})
    string(JSON read GET "${j}" parts ${r} read)
    set(n 1)
    foreach(a 0 1 2)
      string(JSON lo GET "${j}" parts ${r} voxels_lo ${a})
      string(JSON hi GET "${j}" parts ${r} voxels_hi ${a})
      math(EXPR n "${n} * (${hi} - ${lo})")
    endforeach()
    math(EXPR held "${held} + ${n}")
    if(NOT read STREQUAL how)
      message(SEND_ERROR "${name}: rank ${r} read '${read}', not '${how}'")
    endif()
    if(NP GREATER 1 AND NOT n LESS whole)
      message(SEND_ERROR "${name}: rank ${r} holds ${n} voxels, not less than the whole ${whole}")
    endif()
  endforeach()
  if(held LESS whole)
    message(SEND_ERROR "${name}: the parts hold ${held} voxels, fewer than the whole ${whole}")
  endif()
endforeach()
