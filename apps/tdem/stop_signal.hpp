#pragma once
// SIGINT/SIGTERM while a run or a study is under way: the handler only sets a flag, which
// the runs poll between steps, so that they write their outputs and stop (exit code 130).
#include <csignal>

namespace tdem::app {

/// The signal caught (0: none yet).
inline volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" inline void on_stop_signal(int sig) {
  g_stop_signal = sig;
}

/// Catches SIGINT/SIGTERM while it lives.
class StopSignalGuard {
 public:
  StopSignalGuard() {
    g_stop_signal = 0;
    m_int = std::signal(SIGINT, on_stop_signal);
    m_term = std::signal(SIGTERM, on_stop_signal);
  }
  ~StopSignalGuard() {
    std::signal(SIGINT, m_int);
    std::signal(SIGTERM, m_term);
  }
  StopSignalGuard(const StopSignalGuard&) = delete;
  StopSignalGuard& operator=(const StopSignalGuard&) = delete;

 private:
  void (*m_int)(int);
  void (*m_term)(int);
};

}  // namespace tdem::app
