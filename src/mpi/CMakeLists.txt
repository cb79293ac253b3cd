# Open MPI for `mpirun -np N ecosim eval|run` (src/jobs/distributed.hpp): built when CMake finds
# MPI (ECOSIM_WITH_MPI), linked only into the ecosim executable.
add_library(ecosim_mpi STATIC mpi_ranks.cpp)
target_link_libraries(ecosim_mpi PUBLIC ecosim_jobs MPI::MPI_CXX)
ecosim_warnings(ecosim_mpi)
ecosim_layer(ecosim_mpi mpi)
