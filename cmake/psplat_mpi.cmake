# PSPLAT_MPI: MPI and IceT for psplat_mpi, the sort-last distributed renderer (docs/distributed.md).
# Debian 12 packages IceT only inside ParaView: `paraview-dev` ships IceT.h and IceTMPI.h under
# /usr/include/paraview-5.11/vtkicet/src/include, `paraview` the libraries libvtkIceTCore-pv5.11
# and libvtkIceTMPI-pv5.11. ParaView's CMake config exposes IceT only as one of its VTK modules
# (find_package(ParaView) loads hundreds of them), so psplat finds the headers and the two
# libraries directly and wraps them as the imported target psplat::icet.
set(psplat_mpi_packages "libopenmpi-dev openmpi-bin paraview-dev")
# The C API, called from C++ (the project enables no C compiler).
set(MPI_CXX_SKIP_MPICXX ON)
find_package(MPI COMPONENTS CXX)
if(NOT MPI_CXX_FOUND)
  message(FATAL_ERROR "PSPLAT_MPI=ON needs MPI, which CMake did not find: install the Debian packages "
    "${psplat_mpi_packages} (./setup.sh --mpi does), or configure without -DPSPLAT_MPI=ON")
endif()
find_program(PSPLAT_MPIEXEC NAMES mpirun mpiexec HINTS ${MPIEXEC_EXECUTABLE})

file(GLOB psplat_paraview_includes LIST_DIRECTORIES true /usr/include/paraview-*/vtkicet/src/include)
find_path(ICET_INCLUDE_DIR IceT.h HINTS ${ICET_ROOT}/include ${psplat_paraview_includes}
  DOC "the folder holding IceT.h and IceTMPI.h")
find_library(ICET_CORE_LIBRARY NAMES IceTCore vtkIceTCore-pv5.11 vtkIceTCore-pv5.12 vtkIceTCore-pv5.10
  HINTS ${ICET_ROOT}/lib DOC "IceT's core library")
find_library(ICET_MPI_LIBRARY NAMES IceTMPI vtkIceTMPI-pv5.11 vtkIceTMPI-pv5.12 vtkIceTMPI-pv5.10
  HINTS ${ICET_ROOT}/lib DOC "IceT's MPI communicator")
if(NOT ICET_INCLUDE_DIR OR NOT ICET_CORE_LIBRARY OR NOT ICET_MPI_LIBRARY)
  message(FATAL_ERROR "PSPLAT_MPI=ON needs IceT (IceT.h, IceTMPI.h and the IceTCore and IceTMPI libraries), "
    "which CMake did not find (IceT.h: ${ICET_INCLUDE_DIR}; core: ${ICET_CORE_LIBRARY}; MPI: ${ICET_MPI_LIBRARY}): "
    "install the Debian packages ${psplat_mpi_packages} (./setup.sh --mpi does), set ICET_ROOT to another "
    "IceT's prefix, or configure without -DPSPLAT_MPI=ON")
endif()
if(NOT EXISTS "${ICET_INCLUDE_DIR}/IceTMPI.h")
  message(FATAL_ERROR "PSPLAT_MPI=ON: ${ICET_INCLUDE_DIR} has IceT.h but not IceTMPI.h; install paraview-dev")
endif()
add_library(psplat::icet INTERFACE IMPORTED)
set_target_properties(psplat::icet PROPERTIES
  INTERFACE_INCLUDE_DIRECTORIES "${ICET_INCLUDE_DIR}"
  INTERFACE_LINK_LIBRARIES "${ICET_MPI_LIBRARY};${ICET_CORE_LIBRARY};MPI::MPI_CXX")
message(STATUS "psplat: MPI ${MPI_CXX_VERSION}, IceT ${ICET_INCLUDE_DIR} (${ICET_CORE_LIBRARY}), launcher ${PSPLAT_MPIEXEC}")
