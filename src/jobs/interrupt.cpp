#include "jobs/interrupt.hpp"

namespace ecosim {
namespace {

std::atomic<bool> g_interrupted{false};
extern "C" void on_interrupt(int) { g_interrupted = true; }

}  // namespace

InterruptFlag::InterruptFlag() {
  g_interrupted = false;
  previous_ = std::signal(SIGINT, on_interrupt);
}

InterruptFlag::~InterruptFlag() { std::signal(SIGINT, previous_); }

const std::atomic<bool>* InterruptFlag::flag() const { return &g_interrupted; }

}  // namespace ecosim
