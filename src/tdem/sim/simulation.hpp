#pragma once
// Simulation<D>: particles, materials, walls, the neighbour list and the per-step path of a
// coupled thermo-mechanical stage (velocity Verlet, docs/MODEL.md §3–4).
#include <algorithm>
#include <limits>
#include <vector>

#include "tdem/neighbor/neighbor_list.hpp"
#include "tdem/sim/contact_booking.hpp"
#include "tdem/sim/energy_ledger.hpp"
#include "tdem/sim/pair_chunk.hpp"
#include "tdem/sim/part_queues.hpp"
#include "tdem/sim/sim_params.hpp"
#include "tdem/sim/thread_pages.hpp"
#include "tdem/state/material.hpp"
#include "tdem/state/particle_store.hpp"
#include "tdem/thermal/conductance_graph.hpp"
#include "tdem/wall/wall.hpp"

namespace tdem {

/// Counts from the last force evaluation.
struct ContactStats {
  long particle_contacts = 0;      ///< touching particle pairs
  long wall_contacts = 0;          ///< touching particle-wall pairs
  double max_overlap_ratio = 0.0;  ///< max delta / R_min of the pair [-]
};

template <int D>
class Simulation {
 public:
  ParticleStore<D> particles;
  MaterialTable materials;
  std::vector<Wall<D>> walls;
  SimParams<D> params;

  /// Derives masses, inertia and heat capacities, builds the neighbour list and evaluates
  /// the initial forces. Call once after particles, materials, walls and params are set
  /// (materials must be finalized).
  void setup();

  /// One velocity-Verlet step of the coupled stage.
  void step();

  /// Runs n steps.
  void run(long n) {
    for (long k = 0; k < n; ++k) step();
  }

  double time() const { return m_time; }  ///< simulated time [s]
  long step_count() const { return m_steps; }
  /// Thermal sub-steps taken so far because a thermal step exceeded the stable limit.
  long thermal_substeps() const { return m_thermal_substeps; }
  const ContactStats& stats() const { return m_stats; }
  const NeighborList<D>& neighbor_list() const { return m_list; }
  /// Wall k's candidate particles of the last force evaluation (ascending ids; rebuilt with
  /// the neighbour list): the wall's contact data of slot s belongs to particle [s].
  const std::vector<std::uint32_t>& wall_candidates(std::size_t k) const {
    return m_wall_candidates[k];
  }

  /// The ledger now (state accounts computed from the current state).
  EnergyLedger ledger() const;
  /// The ledger total at setup [J].
  double initial_energy() const { return m_initial_energy; }
  /// ledger().total() - initial_energy() [J].
  double closure_error() const { return ledger().total() - m_initial_energy; }

  /// Explicit thermal stability limit min_i m_i c_i / sum_j H_ij from the last force
  /// evaluation [s]; +inf when nothing conducts. Computed on demand from the contacts'
  /// conductances (one pass over the list), once per evaluation.
  double thermal_step_limit() const;
  /// A lower bound of thermal_step_limit() that costs nothing: min_i m_i c_i / n_i over the
  /// particles' conducting list slots n_i, divided by the largest conductance of the last
  /// evaluation [s]; +inf when nothing conducts. A thermal step within it is stable without
  /// the pass over the contacts.
  double thermal_step_bound() const {
    return m_conductance_max > 0.0 ? m_capacity_per_slot / m_conductance_max
                                   : std::numeric_limits<double>::infinity();
  }

  /// The contact network of the last force evaluation as a conductance graph (for the
  /// relaxation stage and the effective-conductivity tool). Wall contacts become reservoir
  /// links (fixed-temperature walls) or constant sources (heat-flux walls).
  ConductanceGraph conductance_graph() const;

  /// Scales every reference radius by `factor` (radius-growth filling); masses, inertia and
  /// heat capacities follow. The ledger's reference is reset (growth does work that no
  /// account holds).
  void rescale_radii(double factor);
  /// Re-evaluates forces, heat rates and conductances at the current state without
  /// advancing contact history (after a change made from outside the step).
  void refresh_forces() { compute_forces(0.0); }
  /// Advances the clock by a relaxation stage's physical time [s] (no mechanics).
  void advance_clock(double seconds) { m_time += seconds; }
  /// Sets the ledger's reference to the current total (a new stage starts its account).
  void reset_ledger_reference() { m_initial_energy = ledger().total(); }
  /// Radii from temperatures: R = R0 (1 + alpha (T - T_ref)).
  void apply_thermal_expansion();
  /// Books heat delivered from outside the step (the relaxation stage's wall and
  /// thermostat exchange) [J].
  void add_external_heat(double to_walls, double to_thermostats) {
    m_heat_thermostats += to_thermostats;
    m_external_wall_heat += to_walls;
  }

  /// Catches a free wall (hammer) and holds it where it is: its kinetic energy is booked
  /// as dissipated (it is caught at its turning point, where that is small).
  void hold_wall(std::size_t k) {
    Wall<D>& w = walls[k];
    m_dissipated += 0.5 * w.mass * norm2(w.velocity);
    w.velocity = Vec<D>{};
    w.held = true;
  }

  /// OpenMP threads the step uses: params.threads, or with 0 omp_get_max_threads()
  /// (OMP_NUM_THREADS), but 1 below 4,096 particles.
  int thread_count() const;

  /// Resets the contact history of every particle with every wall (every candidate slot;
  /// used by tests and generators that place particles by hand).
  void clear_wall_history();

  /// Visits every member that persists from step to step, particles, walls and the
  /// neighbour list included, so that a checkpoint restores the run bit for bit
  /// (src/tdem/io/checkpoint.*). Scratch rebuilt in each force evaluation is not listed;
  /// a persistent member added to this class must be added here.
  template <class Archive>
  void persist(Archive& ar) {
    ar(particles, walls, m_list, m_wall_candidates, m_wall_point_build, m_wall_builds,
       m_any_fixed_motion, m_single_material, m_wall_history, m_wall_conductance, m_wall_flux,
       m_wall_force_old, m_conductance_max, m_t0, m_datum, m_time, m_steps, m_thermal_substeps,
       m_initial_energy, m_dissipated, m_friction_heat, m_damping_heat, m_mindlin_work,
       m_plastic_heat, m_cold_work, m_external_wall_heat, m_heat_thermostats, m_elastic, m_stats);
    m_split_builds = -1;     // the thread split follows the restored list
    m_capacity_builds = -1;  // and so does the thermal limit's bound
    m_limit_evaluation = -1;
    m_entry_candidates = -1;  // and the walls' entries
  }

 private:
  /// kick: the second half-kick of the step follows in the reduction pass; thermal_dt > 0:
  /// so does a thermal step of thermal_dt [s] when one sub-step within the stability bound
  /// makes it. Returns whether it did.
  bool compute_forces(double dt_history, bool kick = false, double thermal_dt = 0.0);
  void pair_kernel(double dt_history);  // simulation_pairs.cpp
  /// Books one evaluation's dissipation by cause [J] through the routing table
  /// (SimParams::heat_routing): the share that became heat, and the rest.
  void book_dissipation(double friction, double damping, double stiffness, double plastic);
  /// The pair kernel's records of every particle (m_hot), any_fixed, single_material and
  /// whether the list needs a rebuild; with dt > 0 the step's first half-kick and drift in
  /// the same pass.
  void pack_records(double dt);
  /// The particles of each of nt threads (nt + 1 bounds, equal counts): thread t's share of
  /// the temperature pass, of the walls' candidate slots, and the rows of its own parts of
  /// the pair kernel.
  const std::uint32_t* thread_split(int nt);
  /// One slice of a thread's rows in the records pass and the reduction: particles
  /// [lo, hi), slice number `slice` (below max(threads, parts); each particle in one).
  struct RowSlice {
    std::uint32_t lo = 0, hi = 0;
    int slice = -1;  // -1: before the first
  };
  /// Whether the particle passes on nt threads follow the pair kernel's parts: each thread
  /// the parts that it ran last (their accumulators and records are in its core's caches,
  /// and a core slowed by other work ran fewer). Not while the parts do not cover the
  /// particles (no kernel yet at this thread count and size): then each thread its range
  /// of thread_split. Before the parallel region, after thread_split(nt).
  bool passes_by_parts(int nt) const {
    const int np = m_part_queues.parts();
    return nt > 1 && np == kernel_parts(nt) && m_row_split.size() == np + 1u &&
           m_row_split[np] == particles.size();
  }
  /// Thread t's next slice after s (from RowSlice{}); false when it has no more. The loop
  /// over a slice's rows stays in the caller, with its restrict pointers (a lambda's
  /// captures would make GCC reload them after every store).
  bool next_thread_rows(int t, bool by_parts, RowSlice& s) const {
    if (!by_parts) {
      if (s.slice >= 0) return false;
      s = {m_thread_split[t], m_thread_split[t + 1], t};
      return true;
    }
    for (int part = s.slice + 1; part < m_part_queues.parts(); ++part)
      if (m_part_queues.owner(part) == t) {
        s = {m_row_split[part], m_row_split[part + 1], part};
        return true;
      }
    return false;
  }
  /// One law for every pair, no rolling resistance: the vectorised contact law over chunks of
  /// list slots, reading and writing the history columns in place (kPerPair: several
  /// materials, constants per pair; kAnyFixed: some particles are held; single_material: the
  /// one material otherwise).
  template <class Law, bool kPerPair, bool kAnyFixed>
  void pair_kernel_chunked(double dt_history, int single_material);
  /// Any case: the fused scalar loop over evaluate_lane, each pair with its own law.
  void pair_kernel_reference(double dt_history, bool any_fixed);
  /// Whether the contacts take the reference kernels (rolling resistance, several laws, or
  /// params.reference_pair_kernel).
  bool reference_kernels() const {
    return params.contact.rolling_resistance || params.reference_pair_kernel ||
           materials.single_law() < 0;
  }
  /// The walls' part of a force evaluation (simulation_walls.cpp): prepare_walls before the
  /// pair kernel's parallel region, walls_of_thread(t) by each thread in it before its
  /// parts (on every wall, the candidate slots of thread t's particles), finish_walls
  /// after it (the walls' forces, contact counts and heat: the threads' partials in thread
  /// order; the counts to m_stats).
  void prepare_walls();
  void walls_of_thread(int t, double dt_history);
  void finish_walls();
  /// A thread's sums on one wall in a force evaluation (added into the wall in thread order).
  struct alignas(64) WallPartial {
    Vec<D> force{};          // [N]
    int contacts = 0;        // touching particles
    double heat = 0.0;       // [J]
    double max_ratio = 0.0;  // largest overlap / R
  };
  /// Contact area of a wall contact of a particle of radius r [m] with contact radius a_c
  /// [m] (the law's) [m^2], for heat-flux walls: pi a^2 in 3D, 2 a t in 2D (t the disk's
  /// thickness, or 2 r for the sphere mass model).
  double wall_contact_area(double r, double a_c) const;
  void update_temperatures(double dt_thermal);
  /// Per-wall candidate lists: every particle that may touch the wall before the next
  /// neighbour-list rebuild (clearance < R + skin), plus any with open wall history. The
  /// old and new lists (both ascending) are merged so that each particle's history moves
  /// from its old slot to its new one; conductances and fluxes start at zero.
  void build_wall_candidates();
  /// m_wall_entry_* from the candidates.
  void build_wall_entries();
  /// m_capacity_per_slot from the list and the wall candidates.
  void count_conducting_slots();
  bool wall_candidates_valid() const;
  /// Sums the np parts' accumulators and the walls' into the particles on nt threads, and
  /// zeroes them for the next evaluation; kick_dt > 0: the step's second half-kick by
  /// kick_dt [s] in the same pass; thermal_dt > 0: the thermal step too, when one sub-step
  /// within thermal_step_bound() makes it (then it returns true).
  bool reduce_accumulators(int nt, int np, double kick_dt, double thermal_dt);
  /// The heat equation's terms on the network of the last force evaluation, in a fixed
  /// order (simulation_heat.cpp): terms.contact(i, j, H) for each list slot (conduction
  /// H (T_i - T_j) from i to j, H [W/K], 0 apart), then per wall and candidate slot
  /// terms.reservoir(i, k, H, T_wall) (fixed-temperature wall k: H (T_i - T_wall) from i
  /// into it) or terms.source(i, k, q) (heat-flux wall k: q [W] into i). contacts = false:
  /// the walls' terms only.
  template <class Terms>
  void visit_heat_terms(Terms&& terms, bool contacts = true) const;
  /// The walls' share of a thermal step of h [s]: conduction to fixed-temperature walls
  /// and the heat-flux walls' input, from the particles' current temperatures.
  void exchange_wall_heat(double h);
  void conduction_rates_from_graph();  // heat_rate from stored conductances and current T
  /// The conductances of the list's slots in the last force evaluation [W/K] (0 apart):
  /// H = (2 k_ij times the contact-radius correction) a, a the law's contact radius that the
  /// list's history keeps, the factor per material pair.
  struct SlotConductance {
    const double* contact_radius;  // per slot [m]
    const int* material;           // per particle
    std::vector<double> factor;    // per material pair (a * n_mat + b) [W/(m K)]
    int n_mat;
    /// Slot k of row i, partner j.
    double operator()(std::size_t i, std::size_t j, std::size_t k) const {
      return factor[material[i] * n_mat + material[j]] * contact_radius[k];
    }
  };
  SlotConductance slot_conductance() const;
  /// The kernels' constants of material pair (a, b).
  PairConstants pair_constants(int a, int b) const {
    return PairConstants::of(materials.pair(a, b), params.contact);
  }

  using Hot = PairParticle<D>;
  /// What a force evaluation adds to a particle (one buffer per part and per wall).
  struct alignas(64) Acc {  // (one cache line: 8 doubles in 3D, 5 and padding in 2D)
    Vec<D> f;
    Spin<D> torque;
    double heat_rate;
    double heat_pending;
    void add(const Acc& b) {
      f += b.f;
      torque += b.torque;
      heat_rate += b.heat_rate;
      heat_pending += b.heat_pending;
    }
  };
  /// Part `part`'s pair accumulators (particle i at [i - m_acc_lo[part]]), zeroed unless a
  /// one-part reduction left them zero.
  Acc* thread_accumulators(int part);
  /// Per-part sums of one force evaluation (padded against false sharing).
  struct alignas(64) Tally {
    double elastic = 0.0, friction = 0.0, damping = 0.0, stiffness = 0.0, plastic = 0.0;
    double max_overlap_ratio = 0.0;
    double max_conductance = 0.0;  // [W/K]
    long contacts = 0;
    /// A contact's energies and conductance (the reference kernels).
    void add(const ContactBooking<D>& b) {
      elastic += b.elastic;
      friction += b.friction;
      damping += b.damping;
      stiffness += b.stiffness;
      plastic += b.plastic;
      max_conductance = std::max(max_conductance, b.conductance);
    }
  };
  /// The rolling input's effective inertia of pair (i, j) [kg m^2] (a held particle acts as
  /// infinitely heavy; two held: 0).
  double rolling_inertia(std::uint32_t i, std::uint32_t j, bool held_i, bool held_j) const {
    const double ii = particles.inertia[i], ij = particles.inertia[j];
    if (held_i && held_j) return 0.0;
    if (held_i) return ij;
    if (held_j) return ii;
    return ii * ij / (ii + ij);
  }
  /// One contact of particle i (candidate slot s) with wall k at overlap delta and unit
  /// normal n through evaluate_lane, or its release when touching is false, into a, tl and
  /// the thread's partial wp of the wall (the reference kernel, and the vector kernel for a
  /// contact that has just opened or whose centre is on or beyond the wall surface).
  void wall_contact_scalar(std::size_t k, std::uint32_t s, std::uint32_t i, bool touching,
                           double delta, const Vec<D>& n, double dt, Acc& a, Tally& tl,
                           WallPartial& wp, double& wall_heat);
  /// Wall k's candidate slots [s_begin, s_end) on thread t through law Law's vector kernel
  /// (Geometry: the wall's, wall_geometries.hpp).
  template <class Law, class Geometry>
  void wall_slots_chunked(std::size_t k, int t, std::uint32_t s_begin, std::uint32_t s_end,
                          double dt_history, Acc* acc, Tally& tl, WallPartial& wp);
  template <class Geometry>
  void wall_slots_reference(std::size_t k, std::uint32_t s_begin, std::uint32_t s_end,
                            double dt_history, Acc* acc, Tally& tl, WallPartial& wp);

  NeighborList<D> m_list;
  std::vector<Hot> m_hot;
  bool m_records_current = false;  // m_hot follows the particles (set by pack_records)
  bool m_list_outdated = true;     // the list needs a rebuild (set by pack_records)
  bool m_acc_zero = false;         // every accumulator is zero (the reduction zeroes them)
  bool m_acc_reusable = false;     // this evaluation may skip zeroing them (set by compute_forces)
  /// parts of the pair kernel per thread (several threads): each thread runs its own, then
  /// takes the last ones left of another's (PartQueues)
  static constexpr int kPartsPerThread = 4;
  /// The pair kernel's parts on nt threads (one thread: one part, all rows).
  static int kernel_parts(int nt) { return nt == 1 ? 1 : kPartsPerThread * nt; }
  PartQueues m_part_queues;  // which thread runs which part of the pair kernel
  int m_threads = 1;         // threads of the current evaluation
  /// per part, per particle of [m_acc_lo, m_acc_hi) (index i - lo)
  std::vector<PageVector<Acc>> m_acc;  // (pages of their own: thread_pages.hpp)
  /// per part: the particles [lo, hi) its pair accumulators cover (its rows and their
  /// partners); only those are zeroed and reduced
  std::vector<std::uint32_t> m_acc_lo, m_acc_hi;
  std::vector<std::vector<Acc>> m_wall_acc;  // per wall, per candidate slot
  /// the walls' candidate slots of each particle (CSR, walls ascending), for the reduction
  std::vector<std::uint32_t> m_wall_entry_offsets, m_wall_entry_wall, m_wall_entry_slot;
  std::vector<Tally> m_tally;             // per part of the pair kernel
  PerThread<Tally> m_wall_tally;          // per thread, its wall slots'
  PerThread<PairBlock<D>> m_blocks;       // per thread: the vectorised kernel's results
  std::vector<std::uint32_t> m_pair_row;  // row (particle i) of each list slot
  /// A thread's buffers of the walls' vector kernel: one chunk's histories, and per lane the
  /// particle and its candidate slot.
  struct alignas(64) WallScratch {  // (a cache line apart: the threads write theirs per lane)
    ContactHistoryColumns<D> history;
    std::uint32_t particle[kPairChunk];
    std::uint32_t slot[kPairChunk];
  };
  PerThread<WallScratch> m_wall_scratch;      // per thread
  std::vector<PairConstants> m_pair_table;    // per material pair (a * n + b)
  std::vector<std::uint32_t> m_row_split;     // rows of part t: [split[t], split[t+1])
  std::vector<std::uint32_t> m_thread_split;  // particles of thread t (thread_split)
  std::vector<double> m_slice_heat;           // per slice of the reduction: heat to thermostats [J]
  PerThread<PageVector<WallPartial>> m_wall_partial;  // per thread, per wall
  long m_split_builds = -1;
  /// Per wall, the candidate particles (ascending ids); slot s of wall k is particle
  /// m_wall_candidates[k][s], and the three per-slot arrays below have the list's length.
  std::vector<std::vector<std::uint32_t>> m_wall_candidates;
  std::vector<Vec<D>> m_wall_point_build;  // wall points when the candidates were built
  long m_wall_builds = -1;                 // list builds when the candidates were built
  long m_candidate_builds = 0;             // builds of the wall candidates (not persisted)
  long m_entry_candidates = -1;            // m_candidate_builds when m_wall_entry_* were built
  bool m_any_fixed_motion = false;         // some particle is held (set by pack_records)
  int m_single_material = -1;              // the one material of all particles, or -1
  /// Per wall, per candidate slot: the contact history with the wall (ξ [m], s_t [N/m],
  /// dashpot forces [N]), carried to the new slot when the candidates are rebuilt.
  std::vector<std::vector<ContactHistory<D>>> m_wall_history;
  /// Per wall, per candidate slot: the conductance to a fixed-temperature wall of the last
  /// evaluation [W/K] (0 apart).
  std::vector<std::vector<double>> m_wall_conductance;
  /// Per wall, per candidate slot: the heat inflow from a heat-flux wall of the last
  /// evaluation [W] (0 apart).
  std::vector<std::vector<double>> m_wall_flux;
  std::vector<Vec<D>> m_wall_force_old;  // wall forces of the previous step [N]
  double m_conductance_max = 0.0;  // the largest contact conductance of the last evaluation [W/K]
  /// min_i m_i c_i / n_i over the particles with n_i > 0 conducting slots (list pairs and
  /// fixed-temperature walls' candidacies) [J/K]: with m_conductance_max a lower bound of
  /// the thermal limit that needs no pass over the contacts
  double m_capacity_per_slot = std::numeric_limits<double>::infinity();
  long m_capacity_builds = -1;               // list builds when m_capacity_per_slot was computed
  long m_capacity_candidates = -1;           // and m_candidate_builds
  long m_evaluations = 0;                    // force evaluations (stamps the cached thermal limit)
  mutable long m_limit_evaluation = -1;      // the evaluation m_limit_cache belongs to
  mutable double m_limit_cache = 0.0;        // [s]
  mutable std::vector<double> m_limit_sums;  // scratch: sum_j H_ij per particle [W/K]
  std::vector<std::uint32_t> m_slot_count;   // scratch: n_i
  std::vector<double> m_t0;                  // initial temperatures [K]
  Vec<D> m_datum{};                          // gravitational datum [m]
  double m_time = 0.0;
  long m_steps = 0;
  long m_thermal_substeps = 0;
  double m_initial_energy = 0.0;
  double m_dissipated = 0.0;
  double m_friction_heat = 0.0;
  double m_damping_heat = 0.0;
  double m_mindlin_work = 0.0;
  double m_plastic_heat = 0.0;        // plastic work turned into heat [J]
  double m_cold_work = 0.0;           // plastic work stored as cold work [J]
  double m_external_wall_heat = 0.0;  // wall heat booked by relaxation stages [J]
  double m_heat_thermostats = 0.0;
  double m_elastic = 0.0;  // stored contact energy at the last force evaluation [J]
  ContactStats m_stats;
};

}  // namespace tdem
