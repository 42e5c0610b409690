# The ranks of tcvol render under mpirun (docs/parallel-ranks.md): the k-d split and its
# visibility order (plain geometry, always built and unit-tested), and with TCVOL_MPI the MPI
# ranks and the IceT compositor. Beside app: it uses renderer and nothing above it.
add_library(tcvol_parallel STATIC kd_split.cpp)
if(TCVOL_MPI)
  target_sources(tcvol_parallel PRIVATE ranks.cpp icet_compositor.cpp)
  target_link_libraries(tcvol_parallel PUBLIC tcvol_icet)
  target_compile_definitions(tcvol_parallel PUBLIC TCVOL_HAVE_MPI=1)
endif()
tcvol_layer_headers(tcvol_parallel parallel)
target_link_libraries(tcvol_parallel PUBLIC tcvol_renderer)
