// The particle-wall contacts of one force evaluation. Each thread takes, on every wall, the
// candidate slots of its own particles (thread_split), in the pair kernel's parallel
// region before its parts of the pair kernel (walls_of_thread). With one law for every pair
// and no rolling resistance, the touching candidates of each wall go in chunks through the
// pair kernel's vector law (pair_chunk.hpp, with the wall as a partner of radius 0: R* = R_i,
// m* = m_i); otherwise (or with params.reference_pair_kernel) the scalar loop over
// evaluate_lane (wall_slots_reference), the reference the vector path is tested against
// (tests/unit/test_threading.cpp). Both use the law of the pair (particle material, wall
// material). A wall's contact history, conductance and flux are kept per candidate slot s
// (particle m_wall_candidates[k][s]), so both loops walk them in order.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "tdem/contact/contact_laws.hpp"
#include "tdem/sim/contact_booking.hpp"
#include "tdem/sim/pair_chunk.hpp"
#include "tdem/sim/simulation.hpp"

namespace tdem {

template <int D>
void Simulation<D>::prepare_walls() {
  const int nt = m_threads;
  const std::size_t n_walls = walls.size();
  m_wall_acc.resize(n_walls);
  for (std::size_t k = 0; k < n_walls; ++k) m_wall_acc[k].resize(m_wall_candidates[k].size());
  // (zeroed in place: no per-step copies of the page-sized per-thread elements)
  if (m_wall_partial.size() != static_cast<std::size_t>(nt)) m_wall_partial.resize(nt);
  if (m_wall_tally.size() != static_cast<std::size_t>(nt)) m_wall_tally.resize(nt);
  for (int t = 0; t < nt; ++t) {
    m_wall_partial[t].assign(n_walls, WallPartial{});
    m_wall_tally[t] = Tally{};
  }
  if (m_blocks.size() < static_cast<std::size_t>(nt)) m_blocks.resize(nt);
  if (m_wall_scratch.size() < static_cast<std::size_t>(nt)) m_wall_scratch.resize(nt);
  thread_split(nt);
}

template <int D>
void Simulation<D>::walls_of_thread(int t, double dt) {
  const bool reference = reference_kernels();
  const int law = materials.single_law();
  const std::uint32_t* range = m_thread_split.data();
  const std::size_t n_walls = walls.size();
  // the candidates ascend: thread t's particles have a contiguous range of slots per wall
  for (std::size_t k = 0; k < n_walls; ++k) {
    const auto& c = m_wall_candidates[k];
    const auto s_begin =
        static_cast<std::uint32_t>(std::lower_bound(c.begin(), c.end(), range[t]) - c.begin());
    const auto s_end = static_cast<std::uint32_t>(
        std::lower_bound(c.begin() + s_begin, c.end(), range[t + 1]) - c.begin());
    Acc* acc = m_wall_acc[k].data();
    std::fill(acc + s_begin, acc + s_end, Acc{});
    WallPartial& wp = m_wall_partial[t][k];
    // the wall's geometry and the run's law, chosen once for the wall's slots
    with_geometry(walls[k].kind, [&]<class G>() {
      if (reference)
        wall_slots_reference<G>(k, s_begin, s_end, dt, acc, m_wall_tally[t], wp);
      else
        with_law(law, [&]<class Law>() {
          wall_slots_chunked<Law, G>(k, t, s_begin, s_end, dt, acc, m_wall_tally[t], wp);
        });
    });
  }
}

template <int D>
void Simulation<D>::finish_walls() {
  const int nt = m_threads;
  const std::size_t n_walls = walls.size();
  long contacts = 0;
  double max_ratio = 0.0;
  for (std::size_t k = 0; k < n_walls; ++k) {  // the threads' partials, in thread order
    Wall<D>& w = walls[k];
    w.force = Vec<D>{};
    w.contacts = 0;
    for (int t = 0; t < nt; ++t) {
      const WallPartial& wp = m_wall_partial[t][k];
      w.force += wp.force;
      w.contacts += wp.contacts;
      w.heat += wp.heat;
      contacts += wp.contacts;
      max_ratio = std::max(max_ratio, wp.max_ratio);
    }
  }
  m_stats.wall_contacts += contacts;
  m_stats.max_overlap_ratio = std::max(m_stats.max_overlap_ratio, max_ratio);
}

template <int D>
double Simulation<D>::wall_contact_area(double r, double a_c) const {
  const double ac = a_c * params.contact.contact_radius_factor;  // [m]
  if constexpr (D == 3) return std::numbers::pi * ac * ac;
  return 2.0 * ac * (params.mass_model == MassModel2D::cylinder ? params.thickness : 2.0 * r);
}

template <int D>
void Simulation<D>::wall_contact_scalar(std::size_t k, std::uint32_t s, std::uint32_t i,
                                        bool touching, double delta, const Vec<D>& n, double dt,
                                        Acc& a, Tally& tl, WallPartial& wp, double& wall_heat) {
  const auto& p = particles;
  const Wall<D>& w = walls[k];
  const Hot& hi = m_hot[i];
  ContactHistory<D>& h = m_wall_history[k][s];
  PairLane<D> c = wall_lane(hi, w.velocity, h);
  // the geometry from the wall (a centre on or beyond the surface has no d = n (R - delta))
  for (int d = 0; d < D; ++d) c.n[d] = n[d];
  c.delta = touching ? delta : 0.0;
  c.r_eff = with_geometry(w.kind, [&]<class G>() { return G::effective_radius(hi.r); });
  c.m_eff = hi.mass;
  const PairParams& pp = materials.pair(p.material[i], w.material);
  const PairConstants& q = m_pair_table[p.material[i] * materials.size() + w.material];
  with_law(pp.law, [&]<class Law>() { evaluate_lane_geometry_set<Law, D>(c, q, dt); });
  RollingInput<D> roll;
  const bool rolling = params.contact.rolling_resistance;
  if (rolling) roll = {hi.w, p.fixed_motion(i) ? 0.0 : p.inertia[i]};
  const ContactBooking<D> b =
      book_lane(c, touching, q, params.heat_routing(), rolling ? &roll : nullptr, dt, h);
  tl.add(b);
  a.heat_pending += b.heat_i;
  wall_heat += b.heat_j;
  if (!touching) return;
  a.f += b.force;
  a.torque += b.torque_i;
  wp.force -= b.force;
  ++wp.contacts;
  wp.max_ratio = std::max(wp.max_ratio, delta / hi.r);
  // conduction into the wall by its thermal condition
  if (w.thermal == WallThermal::fixed_temperature) {
    const double g = b.conductance;
    a.heat_rate -= g * (hi.temperature - w.temperature);
    m_wall_conductance[k][s] = g;
  } else if (w.thermal == WallThermal::heat_flux) {
    const double flux = w.heat_flux * wall_contact_area(hi.r, c.a_c);
    a.heat_rate += flux;
    m_wall_flux[k][s] = flux;
  }
}

template <int D>
template <class Law, class Geometry>
void Simulation<D>::wall_slots_chunked(std::size_t k, int t, std::uint32_t s_begin,
                                       std::uint32_t s_end, double dt, Acc* acc, Tally& tl,
                                       WallPartial& wp) {
  auto& p = particles;
  const int n_mat = materials.size();
  const PairConstants* table = m_pair_table.data();  // (compute_forces fills it)
  const HeatRouting heat = params.heat_routing();
  PairBlock<D>& blk = m_blocks[t];
  WallScratch& scratch = m_wall_scratch[t];
  if (scratch.history.size() != kPairChunk) {
    scratch.history.set_law_columns(kLawHistory);  // (one chunk: every law's columns)
    scratch.history.assign_empty(kPairChunk);
  }
  PairSlots<D> slots{};
  slots.use_history(scratch.history);

  const Wall<D>& w = walls[k];
  const auto& candidates = m_wall_candidates[k];
  // per candidate slot s (particle candidates[s])
  ContactHistory<D>* hist = m_wall_history[k].data();
  double* wall_h = m_wall_conductance[k].data();
  double* wall_q = m_wall_flux[k].data();
  double wall_heat = 0.0;
  int count = 0;

  // the chunk's touching candidates through the vector law, then into the particles
  auto flush = [&] {
    evaluate_slots<Law, D, true, true>(slots, 0, count, PairConstants{}, heat, dt, blk);
    for (int l = 0; l < count; ++l) {
      const std::uint32_t i = scratch.particle[l], s = scratch.slot[l];
      hist[s] = scratch.history.get(l);
      Acc& a = acc[s];
      Vec<D> f;
      for (int d = 0; d < D; ++d) f[d] = blk.force[d][l];
      a.f += f;
      if constexpr (D == 3) {
        for (int d = 0; d < 3; ++d) a.torque[d] += blk.torque_i[d][l];
      } else {
        a.torque += blk.torque_i[0][l];
      }
      wp.force -= f;
      ++wp.contacts;
      wp.max_ratio = std::max(wp.max_ratio, blk.overlap_ratio[l]);
      tl.elastic += blk.elastic[l];
      tl.friction += blk.friction[l];
      tl.damping += blk.damping[l];
      tl.stiffness += blk.stiffness[l];
      if constexpr (Law::kPlastic) tl.plastic += blk.plastic[l];
      a.heat_pending += blk.heat_i[l];
      wall_heat += blk.heat_j[l];
      // conduction into the wall by its thermal condition
      if (w.thermal == WallThermal::fixed_temperature) {
        const double g = blk.conductance[l];
        a.heat_rate -= blk.heat_flow[l];  // g (T_i - T_wall)
        tl.max_conductance = std::max(tl.max_conductance, g);
        wall_h[s] = g;
      } else if (w.thermal == WallThermal::heat_flux) {
        const double q = w.heat_flux * wall_contact_area(m_hot[i].r, blk.a_c[l]);
        a.heat_rate += q;
        wall_q[s] = q;
      }
    }
    count = 0;
  };

  for (std::uint32_t s = s_begin; s < s_end; ++s) {
    const std::uint32_t i = candidates[s];
    const Hot& hi = m_hot[i];
    wall_h[s] = 0.0;
    wall_q[s] = 0.0;
    double delta = 0.0;
    Vec<D> n{};
    if (!Geometry::touch(w, hi.x, hi.r, delta, n)) {
      if (hist[s].active())
        wall_contact_scalar(k, s, i, false, delta, n, dt, acc[s], tl, wp, wall_heat);
      continue;
    }
    if (!(delta < hi.r)) {  // centre on or beyond the surface: no d = n (R - delta)
      wall_contact_scalar(k, s, i, true, delta, n, dt, acc[s], tl, wp, wall_heat);
      continue;
    }
    // the wall as a partner of radius 0 at the contact point: d = n (R - delta)
    const int l = count;
    for (int d = 0; d < D; ++d) {
      blk.d[d][l] = n[d] * (hi.r - delta);
      blk.v_rel[d][l] = hi.v[d] - w.velocity[d];
    }
    if constexpr (D == 3) {
      for (int d = 0; d < 3; ++d) blk.w_lever[d][l] = hi.r * hi.w[d];
    } else {
      blk.w_lever[0][l] = hi.r * hi.w;
    }
    blk.r_i[l] = hi.r;
    blk.r_j[l] = 0.0;
    blk.m_num[l] = hi.mass;
    blk.m_den[l] = 1.0;
    blk.touching[l] = 1.0;
    blk.temperature_drop[l] = hi.temperature - w.temperature;
    blk.template set_params<Law::kConstants>(l, table[p.material[i] * n_mat + w.material]);
    scratch.history.set(l, hist[s]);
    scratch.particle[l] = i;
    scratch.slot[l] = s;
    if (++count == kPairChunk) flush();
  }
  if (count > 0) flush();
  wp.heat += wall_heat;
}

template <int D>
template <class Geometry>
void Simulation<D>::wall_slots_reference(std::size_t k, std::uint32_t s_begin, std::uint32_t s_end,
                                         double dt, Acc* acc, Tally& tl, WallPartial& wp) {
  const Wall<D>& w = walls[k];
  const auto& candidates = m_wall_candidates[k];
  // per candidate slot s (particle candidates[s])
  const ContactHistory<D>* hist = m_wall_history[k].data();
  double* wall_h = m_wall_conductance[k].data();
  double* wall_q = m_wall_flux[k].data();
  double wall_heat = 0.0;
  for (std::uint32_t s = s_begin; s < s_end; ++s) {
    const std::uint32_t i = candidates[s];
    const Hot& hi = m_hot[i];
    double delta = 0.0;
    Vec<D> n{};
    wall_h[s] = 0.0;
    wall_q[s] = 0.0;
    const bool touching = Geometry::touch(w, hi.x, hi.r, delta, n);
    if (touching || hist[s].active())
      wall_contact_scalar(k, s, i, touching, delta, n, dt, acc[s], tl, wp, wall_heat);
  }
  wp.heat += wall_heat;
}

template void Simulation<2>::prepare_walls();
template void Simulation<3>::prepare_walls();
template void Simulation<2>::walls_of_thread(int, double);
template void Simulation<3>::walls_of_thread(int, double);
template void Simulation<2>::finish_walls();
template void Simulation<3>::finish_walls();

}  // namespace tdem
