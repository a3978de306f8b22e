#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a long run: while a StopSignals object lives, those signals
// only note that a stop was asked for, so that the run can write its checkpoint at the end of the
// step and stop cleanly (a study's runner stops its cases with SIGTERM, and a case's process gets
// it when its runner dies). The handlers in place before are restored afterwards.
#include <csignal>

#include "core/error.hpp"

namespace spreadsim {

class StopSignals {
 public:
  StopSignals();
  ~StopSignals();
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

  // The signal that asked for a stop, or 0.
  static int requested();

 private:
  struct sigaction previous_interrupt_ {
  }, previous_terminate_{};
};

// A run stopped by a signal after writing its checkpoint; the CLI exits with 128 + the signal.
class Stopped : public Error {
 public:
  Stopped(int signal, const std::string& what) : Error(what), signal_(signal) {}
  int signal() const { return signal_; }

 private:
  int signal_;
};

}  // namespace spreadsim
