#pragma once
// run.log: every line the run printed (start-up report, warnings, progress, results),
// kept in memory and written to the run folder with the other outputs.
#include <cstddef>
#include <iosfwd>
#include <string>

namespace tdem::io {

/// Several runs may print at once (a study runs its systems in parallel): every print of a
/// RunLog or a ProgressMeter holds one process-wide lock, so lines never interleave, and a
/// log's prefix ("[A] ") tells them apart. The prefix goes to the screen only, not into
/// text().
class RunLog {
 public:
  /// echo: where lines are printed as they come (stdout or stderr); nullptr = silent
  explicit RunLog(std::ostream* echo, std::string prefix = {})
      : m_echo(echo), m_prefix(std::move(prefix)) {}
  /// Prints and records one line (no newline needed).
  void line(const std::string& text);
  /// Prints to another stream, still recorded (progress to stderr).
  void line(const std::string& text, std::ostream& to);
  /// Prints to a stream without recording it (nullptr: nowhere).
  void print(const std::string& text, std::ostream* to) const;
  const std::string& text() const { return m_text; }
  const std::string& prefix() const { return m_prefix; }
  /// The recorded text (checkpoints; the prefix and echo belong to this process).
  template <class Archive>
  void persist(Archive& ar) {
    ar(m_text);
  }

 private:
  std::ostream* m_echo;
  std::string m_prefix;
  std::string m_text;
};

/// Writes text to a stream under the process-wide output lock.
void locked_write(std::ostream& to, const std::string& text);

/// Human-readable elapsed time: "850 ms", "12.3 s", "4 min 05 s", "2 h 03 min".
std::string format_duration(double seconds);

/// Progress reports at a wall-clock interval. On a terminal one line is rewritten in place
/// (\r) and not kept in the log; otherwise each report is a plain line, kept in the log.
class ProgressMeter {
 public:
  /// interval [s wall clock], 0 = never; to: where reports go (stderr)
  ProgressMeter(RunLog& log, std::ostream& to, double interval, bool terminal);
  /// A new stage: its label ("2/3 impact"), where it has one its duration [s] (0 = ends on
  /// a condition: no ETA), and the run's step count so far (< 0: not counted).
  void begin_stage(std::string label, double duration, long steps);
  /// True when a report is due (reads the clock).
  bool due() const;
  /// Reports: simulated time [s], time since the stage began [s], mechanical steps of the
  /// run (< 0: not counted, e.g. relaxation), the fraction of the stage done (< 0: unknown)
  /// and extra text.
  void report(double time, double stage_time, long steps, double done, const std::string& extra);
  /// Erases the updating terminal line (call before printing anything else).
  void clear();
  double elapsed() const;        ///< wall clock since construction [s]
  double stage_elapsed() const;  ///< wall clock since the stage began [s]

 private:
  RunLog& m_log;
  std::ostream& m_to;
  double m_interval;
  bool m_terminal;
  std::string m_label;
  double m_duration = 0.0;
  double m_start, m_stage_start, m_last;
  long m_last_steps = -1;
  std::size_t m_width = 0;  // length of the line on the terminal
};

}  // namespace tdem::io
