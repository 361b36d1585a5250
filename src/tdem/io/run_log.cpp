#include "tdem/io/run_log.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <mutex>
#include <ostream>

namespace tdem::io {

namespace {
std::mutex& output_mutex() {
  static std::mutex m;
  return m;
}
}  // namespace

void locked_write(std::ostream& to, const std::string& text) {
  const std::lock_guard<std::mutex> lock(output_mutex());
  to << text << std::flush;
}

void RunLog::print(const std::string& text, std::ostream* to) const {
  if (to) locked_write(*to, m_prefix + text + "\n");
}

void RunLog::line(const std::string& text) {
  m_text += text + "\n";
  print(text, m_echo);
}

void RunLog::line(const std::string& text, std::ostream& to) {
  m_text += text + "\n";
  print(text, &to);
}

std::string format_duration(double s) {
  if (!std::isfinite(s) || s < 0.0) return "?";
  if (s < 1.0) return fmt::format("{:.0f} ms", s * 1e3);
  if (s < 60.0) return fmt::format("{:.1f} s", s);
  const long t = std::lround(s);
  if (t < 3600) return fmt::format("{} min {:02d} s", t / 60, t % 60);
  return fmt::format("{} h {:02d} min", t / 3600, (t % 3600) / 60);
}

namespace {
double now() {
  using clock = std::chrono::steady_clock;
  return std::chrono::duration<double>(clock::now().time_since_epoch()).count();
}
}  // namespace

ProgressMeter::ProgressMeter(RunLog& log, std::ostream& to, double interval, bool terminal)
    : m_log(log),
      m_to(to),
      m_interval(interval),
      m_terminal(terminal),
      m_start(now()),
      m_stage_start(m_start),
      m_last(m_start) {}

double ProgressMeter::elapsed() const {
  return now() - m_start;
}

double ProgressMeter::stage_elapsed() const {
  return now() - m_stage_start;
}

void ProgressMeter::begin_stage(std::string label, double duration, long steps) {
  m_label = std::move(label);
  m_duration = duration;
  m_stage_start = m_last = now();
  m_last_steps = steps;
}

bool ProgressMeter::due() const {
  return m_interval > 0.0 && now() - m_last >= m_interval;
}

void ProgressMeter::report(double time, double stage_time, long steps, double done,
                           const std::string& extra) {
  const double t = now();
  std::string line =
      fmt::format("progress [{}]: t = {:.6g} s, stage {:.4g} s", m_label, time, stage_time);
  if (m_duration > 0.0) line += fmt::format(" of {:.4g} s", m_duration);
  if (done >= 0.0) line += fmt::format(" ({:.1f}%)", 100.0 * done);
  if (steps >= 0) {
    line += fmt::format(", {} steps", steps);
    if (m_last_steps >= 0 && t > m_last)
      line +=
          fmt::format(", {:.3g} steps/s", static_cast<double>(steps - m_last_steps) / (t - m_last));
    m_last_steps = steps;
  }
  if (done > 0.0 && done < 1.0)
    line += ", ETA " + format_duration((t - m_stage_start) * (1.0 - done) / done);
  if (!extra.empty()) line += ", " + extra;
  m_last = t;
  if (!m_terminal) {
    m_log.line(line, m_to);
    return;
  }
  const std::size_t width = line.size();
  if (width < m_width) line.append(m_width - width, ' ');
  m_width = width;
  locked_write(m_to, "\r" + m_log.prefix() + line);
}

void ProgressMeter::clear() {
  if (!m_terminal || m_width == 0) return;
  locked_write(m_to, "\r" + std::string(m_width + m_log.prefix().size(), ' ') + "\r");
  m_width = 0;
}

}  // namespace tdem::io
