#include "core/stop_signals.hpp"

#include <atomic>

namespace spreadsim {
namespace {

std::atomic<int> stop_signal{0};

extern "C" void note_stop(int signal) {
  stop_signal.store(signal, std::memory_order_relaxed);
}

}  // namespace

StopSignals::StopSignals() {
  stop_signal.store(0, std::memory_order_relaxed);
  struct sigaction action {};
  action.sa_handler = note_stop;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, &previous_interrupt_);
  sigaction(SIGTERM, &action, &previous_terminate_);
}

StopSignals::~StopSignals() {
  sigaction(SIGINT, &previous_interrupt_, nullptr);
  sigaction(SIGTERM, &previous_terminate_, nullptr);
}

int StopSignals::requested() {
  return stop_signal.load(std::memory_order_relaxed);
}

}  // namespace spreadsim
