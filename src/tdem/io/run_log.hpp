#pragma once
// run.log: every line the run printed (start-up report, warnings, progress, results),
// kept in memory and written to the run folder with the other outputs.
#include <iosfwd>
#include <string>

namespace tdem::io {

class RunLog {
 public:
  /// echo: where lines are printed as they come (stdout or stderr); nullptr = silent
  explicit RunLog(std::ostream* echo) : m_echo(echo) {}
  /// Prints and records one line (no newline needed).
  void line(const std::string& text);
  /// Prints to another stream, still recorded (progress to stderr).
  void line(const std::string& text, std::ostream& to);
  const std::string& text() const { return m_text; }

 private:
  std::ostream* m_echo;
  std::string m_text;
};

/// Human-readable elapsed time: "850 ms", "12.3 s", "4 min 05 s", "2 h 03 min".
std::string format_duration(double seconds);

/// Progress lines at a wall-clock interval: simulated time, steps/s and ETA.
class ProgressMeter {
 public:
  /// interval [s wall clock], 0 = never; duration: simulated time of the whole run [s]
  ProgressMeter(double interval, double duration);
  /// A line when one is due (else empty): call after each step or batch of steps.
  std::string update(double sim_time, long steps);
  double elapsed() const;  ///< wall clock since construction [s]

 private:
  double m_interval, m_duration;
  double m_start, m_last;
  long m_last_steps = 0;
};

}  // namespace tdem::io
