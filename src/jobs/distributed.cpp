#include "jobs/distributed.hpp"

namespace ecosim {
namespace {
DistributedRanks* g_ranks = nullptr;
}  // namespace

DistributedRanks* distributed_ranks() { return g_ranks; }
void set_distributed_ranks(DistributedRanks* ranks) { g_ranks = ranks; }

}  // namespace ecosim
