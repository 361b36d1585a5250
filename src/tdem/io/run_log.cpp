#include "tdem/io/run_log.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <ostream>

namespace tdem::io {

void RunLog::line(const std::string& text) {
  m_text += text + "\n";
  if (m_echo) *m_echo << text << "\n" << std::flush;
}

void RunLog::line(const std::string& text, std::ostream& to) {
  m_text += text + "\n";
  to << text << "\n" << std::flush;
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

ProgressMeter::ProgressMeter(double interval, double duration)
    : m_interval(interval), m_duration(duration), m_start(now()), m_last(m_start) {}

double ProgressMeter::elapsed() const {
  return now() - m_start;
}

std::string ProgressMeter::update(double sim_time, long steps) {
  if (m_interval <= 0.0) return {};
  const double t = now();
  if (t - m_last < m_interval) return {};
  const double rate = static_cast<double>(steps - m_last_steps) / (t - m_last);
  m_last = t;
  m_last_steps = steps;
  const double done = m_duration > 0.0 ? sim_time / m_duration : 1.0;
  const double eta = done > 0.0 ? (t - m_start) * (1.0 - done) / done : -1.0;
  return fmt::format(
      "progress: t = {:.6g} s of {:.6g} s ({:.1f}%), {} steps, {:.3g} steps/s, "
      "ETA {}",
      sim_time, m_duration, 100.0 * done, steps, rate, format_duration(eta));
}

}  // namespace tdem::io
