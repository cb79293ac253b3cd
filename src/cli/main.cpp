// ecosim: the command-line entry point. All work is in the ecosim_cli library.
#include "cli/cli_app.hpp"

int main(int argc, char** argv) { return ecosim::run_cli(argc, argv); }
