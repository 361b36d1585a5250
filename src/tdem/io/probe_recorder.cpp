#include "tdem/io/probe_recorder.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "tdem/core/error.hpp"

namespace tdem::io {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// below this fraction of its largest excursion, a probe's final change counts as none
constexpr double kMinNetChange = 0.1;

template <int D>
Vec<D> to_vec(const std::array<double, 3>& a) {
  Vec<D> v;
  for (int d = 0; d < D; ++d) v[d] = a[d];
  return v;
}
}  // namespace

template <int D>
void effective_temperatures(const ParticleStore<D>& p, std::vector<double>& out) {
  out.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool pending = !p.fixed_temperature(i) && p.heat_capacity[i] > 0.0;
    out[i] = p.temperature[i] + (pending ? p.heat_pending[i] / p.heat_capacity[i] : 0.0);
  }
}

ProbeRecorder::ProbeRecorder(std::vector<ProbeSpec> specs, int dimension)
    : m_specs(std::move(specs)), m_dim(dimension), m_values(m_specs.size()) {}

template <int D>
std::vector<std::string> ProbeRecorder::begin_stage(const std::string& stage,
                                                    const ParticleStore<D>& p) {
  std::vector<std::string> warnings;
  m_stage_names.push_back(stage);
  auto& members = m_members.emplace_back();
  for (const ProbeSpec& s : m_specs) {
    try {
      members.push_back(
          s.box ? Probe::in_box<D>(s.name, p, to_vec<D>(s.box_min), to_vec<D>(s.box_max))
                : Probe::at_point<D>(s.name, p, to_vec<D>(s.point)));
    } catch (const InputError&) {
      members.emplace_back(std::nullopt);
      warnings.push_back(fmt::format(
          "probe \"{}\": {} at the start of stage \"{}\"; it reads "
          "NaN in this stage",
          s.name, s.box ? "its box holds no particle centre" : "there are no particles", stage));
    }
  }
  return warnings;
}

template <int D>
void ProbeRecorder::sample(double time, double stage_time, const ParticleStore<D>& p) {
  if (m_members.empty()) return;
  effective_temperatures(p, m_scratch);
  m_stage_of.push_back(static_cast<int>(m_members.size()) - 1);
  m_time.push_back(time);
  m_stage_time.push_back(stage_time);
  const auto& members = m_members.back();
  for (std::size_t k = 0; k < m_specs.size(); ++k)
    m_values[k].push_back(members[k] ? members[k]->temperature(m_scratch) : kNaN);
}

std::string ProbeRecorder::csv() const {
  std::string out = "stage,time";
  for (const ProbeSpec& s : m_specs) out += "," + s.name;
  out += "\n";
  for (std::size_t r = 0; r < m_time.size(); ++r) {
    out += fmt::format("{},{:.10g}", m_stage_names[m_stage_of[r]], m_time[r]);
    for (const auto& v : m_values) out += fmt::format(",{:.12g}", v[r]);
    out += "\n";
  }
  return out;
}

std::vector<ProbeSummary> ProbeRecorder::analyse(int stage, double t0, double t1) const {
  return analyse_impl(stage, t0, t1, nullptr);
}

std::vector<ProbeSummary> ProbeRecorder::analyse_rise(int stage,
                                                      std::array<double, 2> fractions) const {
  return analyse_impl(stage, kNaN, kNaN, &fractions);
}

namespace {

/// The rising part of a series (see analyse_rise) [s]; NaN when it has none.
std::array<double, 2> rise_window(const std::vector<double>& t, const std::vector<double>& rise,
                                  const std::array<double, 2>& fractions) {
  std::array<double, 2> w{kNaN, kNaN};
  if (rise.empty() || !(std::abs(rise.back()) > 0.0)) return w;
  const double final = rise.back();
  std::size_t hi = rise.size();
  for (std::size_t k = 0; k < rise.size(); ++k)
    if (rise[k] / final >= fractions[1]) {
      hi = k;
      break;
    }
  if (hi == rise.size()) return w;
  for (std::size_t k = hi + 1; k-- > 0;)
    if (rise[k] / final <= fractions[0]) {
      // the fit needs t > 0: a window that opens at the stage's first sample (t = 0)
      // opens at the next one
      std::size_t a = k;
      while (a < hi && !(t[a] > 0.0)) ++a;
      w = {t[a], t[hi]};
      return w;
    }
  return w;
}

}  // namespace

std::vector<ProbeSummary> ProbeRecorder::analyse_impl(int stage, double t0, double t1,
                                                      const std::array<double, 2>* rise_fr) const {
  std::vector<ProbeSummary> out;
  const int member_stage = stage >= 0 ? stage : static_cast<int>(m_members.size()) - 1;
  for (std::size_t k = 0; k < m_specs.size(); ++k) {
    const ProbeSpec& s = m_specs[k];
    ProbeSummary ps;
    ps.name = s.name;
    ps.kind = s.box ? "box" : "point";
    const std::array<double, 3> c = s.box
                                        ? std::array<double, 3>{0.5 * (s.box_min[0] + s.box_max[0]),
                                                                0.5 * (s.box_min[1] + s.box_max[1]),
                                                                0.5 * (s.box_min[2] + s.box_max[2])}
                                        : s.point;
    ps.position.assign(c.begin(), c.begin() + m_dim);
    if (member_stage >= 0 && m_members[member_stage][k])
      ps.members = static_cast<long>(m_members[member_stage][k]->members().size());
    ps.fit_stage = stage >= 0 ? m_stage_names[stage] : "";
    ps.fit_t0 = t0;
    ps.fit_t1 = t1;
    // the series: rows of the stage (or all), NaN rows left out
    std::vector<double> t, rise;
    double base = kNaN;
    for (std::size_t r = 0; r < m_time.size(); ++r) {
      if (stage >= 0 && m_stage_of[r] != stage) continue;
      const double v = m_values[k][r];
      if (std::isnan(v)) continue;
      if (std::isnan(base)) base = v;
      t.push_back(stage >= 0 ? m_stage_time[r] : m_time[r]);
      rise.push_back(v - base);
    }
    ps.initial_temperature = base;
    if (rise_fr) {
      const std::array<double, 2> w = rise_window(t, rise, *rise_fr);
      ps.fit_t0 = w[0];
      ps.fit_t1 = w[1];
    }
    ps.fit = std::isnan(ps.fit_t0) ? LogFit{kNaN, kNaN, kNaN, 0}
                                   : fit_log_law(t, rise, ps.fit_t0, ps.fit_t1);
    ps.t_half = time_to_half_rise(t, rise);
    // a probe that ends about where it began (heat passed through it) has no rise to
    // halve: its final change is under kMinNetChange of its largest excursion
    double excursion = 0.0;
    for (double r : rise) excursion = std::max(excursion, std::abs(r));
    if (!rise.empty() && std::abs(rise.back()) < kMinNetChange * excursion) {
      ps.t_half = kNaN;
      if (rise_fr) ps.fit = LogFit{kNaN, kNaN, kNaN, 0};
    }
    ps.final_rise = rise.empty() ? kNaN : rise.back();
    out.push_back(std::move(ps));
  }
  return out;
}

#define TDEM_INSTANTIATE_RECORDER(D)                                                        \
  template void effective_temperatures<D>(const ParticleStore<D>&, std::vector<double>&);   \
  template std::vector<std::string> ProbeRecorder::begin_stage<D>(const std::string&,       \
                                                                  const ParticleStore<D>&); \
  template void ProbeRecorder::sample<D>(double, double, const ParticleStore<D>&);
TDEM_INSTANTIATE_RECORDER(2)
TDEM_INSTANTIATE_RECORDER(3)

}  // namespace tdem::io
