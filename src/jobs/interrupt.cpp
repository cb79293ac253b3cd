#include "jobs/interrupt.hpp"

#include <unistd.h>

namespace ecosim {
namespace {

std::atomic<bool> g_interrupted{false};
std::atomic<bool> g_installed{false};
std::atomic<bool> g_second_exits{true};
extern "C" void on_interrupt(int) {
  if (g_interrupted.exchange(true) && g_second_exits) _exit(130);
}

}  // namespace

InterruptFlag::InterruptFlag() {
  g_interrupted = false;
  g_installed = true;
  previous_ = std::signal(SIGINT, on_interrupt);
  previous_term_ = std::signal(SIGTERM, on_interrupt);
}

InterruptFlag::~InterruptFlag() {
  std::signal(SIGINT, previous_);
  std::signal(SIGTERM, previous_term_);
  g_installed = false;
}

bool interrupt_requested() { return g_installed && g_interrupted; }

void interrupt_as_worker() { g_second_exits = false; }

const std::atomic<bool>* InterruptFlag::flag() const { return &g_interrupted; }

}  // namespace ecosim
