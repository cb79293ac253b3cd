// ecosim: the command-line entry point. All work is in the ecosim_cli library; with Open MPI
// (ECOSIM_HAVE_MPI) and started by mpirun, the process is one rank of an MPI job
// (src/jobs/distributed.hpp).
#include "cli/cli_app.hpp"

#ifdef ECOSIM_HAVE_MPI
#include "mpi/mpi_ranks.hpp"

int main(int argc, char** argv) {
  ecosim::MpiSession mpi(argc, argv);
  const int code = ecosim::run_cli(argc, argv);
  // A failure on any rank stops the whole job (the others may be waiting for it).
  if (mpi.active() && mpi.size() > 1 && code != 0) mpi.abort(code);
  return code;
}
#else
int main(int argc, char** argv) { return ecosim::run_cli(argc, argv); }
#endif
