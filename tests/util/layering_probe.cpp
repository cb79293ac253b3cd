// Not a test: the source that the CTest `layering_refuses_upward_include` tries to build. It sits
// in the util layer and includes the jobs layer; the build must refuse it ("jobs/job.hpp: No such
// file or directory"), which shows that a lower layer cannot see an upper one.
#include "jobs/job.hpp"

int main() { return 0; }
