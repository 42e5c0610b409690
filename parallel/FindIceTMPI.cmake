# MPI and IceT for the ranks of docs/parallel-ranks.md. IceT comes with ParaView (Debian:
# paraview-dev), its headers under <prefix>/include/paraview-X.Y/vtkicet/src/include and its
# libraries named vtkIceTCore-pvX.Y / vtkIceTMPI-pvX.Y. ParaView's own CMake package would
# bring VTK's and Qt's in with it; two find_path / find_library calls are all tcvol needs.
# Sets TCVOL_MPI OFF (with a message) when either is missing; else defines tcvol::icet.
find_package(MPI COMPONENTS C QUIET)
file(GLOB _tcvol_icet_hints /usr/include/paraview-*/vtkicet/src/include /usr/local/include/paraview-*/vtkicet/src/include)
find_path(ICET_INCLUDE_DIR IceTMPI.h HINTS ${_tcvol_icet_hints})
file(GLOB _tcvol_icet_core /usr/lib/*/libvtkIceTCore-pv*.so /usr/lib/libvtkIceTCore-pv*.so /usr/local/lib/libvtkIceTCore-pv*.so)
file(GLOB _tcvol_icet_mpi /usr/lib/*/libvtkIceTMPI-pv*.so /usr/lib/libvtkIceTMPI-pv*.so /usr/local/lib/libvtkIceTMPI-pv*.so)
set(_tcvol_icet_core_names IceTCore)
set(_tcvol_icet_mpi_names IceTMPI)
foreach(f ${_tcvol_icet_core})
  get_filename_component(n ${f} NAME_WLE)
  string(REGEX REPLACE "^lib" "" n ${n})
  list(APPEND _tcvol_icet_core_names ${n})
endforeach()
foreach(f ${_tcvol_icet_mpi})
  get_filename_component(n ${f} NAME_WLE)
  string(REGEX REPLACE "^lib" "" n ${n})
  list(APPEND _tcvol_icet_mpi_names ${n})
endforeach()
find_library(ICET_CORE_LIBRARY NAMES ${_tcvol_icet_core_names})
find_library(ICET_MPI_LIBRARY NAMES ${_tcvol_icet_mpi_names})
if(MPI_C_FOUND AND ICET_INCLUDE_DIR AND ICET_CORE_LIBRARY AND ICET_MPI_LIBRARY)
  add_library(tcvol_icet INTERFACE)
  target_include_directories(tcvol_icet SYSTEM INTERFACE ${ICET_INCLUDE_DIR})
  target_link_libraries(tcvol_icet INTERFACE ${ICET_MPI_LIBRARY} ${ICET_CORE_LIBRARY} MPI::MPI_C)
  # The C API from C++: without the deprecated MPI C++ bindings (a library of their own).
  target_compile_definitions(tcvol_icet INTERFACE OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  find_program(TCVOL_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})
  message(STATUS "tcvol: MPI ${MPI_C_VERSION} and IceT (${ICET_INCLUDE_DIR}): tcvol render runs under ${TCVOL_MPIEXEC}")
else()
  message(STATUS "tcvol: MPI (${MPI_C_FOUND}) or IceT (${ICET_INCLUDE_DIR}, ${ICET_CORE_LIBRARY}, ${ICET_MPI_LIBRARY}) "
                 "not found: building without ranks (scripts/install-deps.sh installs both)")
  set(TCVOL_MPI OFF)
endif()
