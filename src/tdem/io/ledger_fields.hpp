#pragma once
// The accounts of the EnergyLedger by name, in the column order of energy.csv and the keys
// of summary.json.
#include <utility>

#include "tdem/sim/energy_ledger.hpp"

namespace tdem::io {

inline constexpr std::pair<const char*, double EnergyLedger::*> kLedgerFields[] = {
    {"kinetic", &EnergyLedger::kinetic},
    {"rotational", &EnergyLedger::rotational},
    {"elastic", &EnergyLedger::elastic},
    {"gravitational", &EnergyLedger::gravitational},
    {"hammer_kinetic", &EnergyLedger::hammer_kinetic},
    {"wall_work", &EnergyLedger::wall_work},
    {"heat_particles", &EnergyLedger::heat_particles},
    {"heat_walls", &EnergyLedger::heat_walls},
    {"heat_thermostats", &EnergyLedger::heat_thermostats},
    {"dissipated", &EnergyLedger::dissipated},
    {"cold_work", &EnergyLedger::cold_work},
    {"friction_heat", &EnergyLedger::friction_heat},
    {"damping_heat", &EnergyLedger::damping_heat},
    {"mindlin_work", &EnergyLedger::mindlin_work},
    {"plastic_heat", &EnergyLedger::plastic_heat},
};

/// True for the fields that break down another account by cause (not accounts themselves).
constexpr bool is_breakdown_field(double EnergyLedger::*member) {
  return member == &EnergyLedger::friction_heat || member == &EnergyLedger::damping_heat ||
         member == &EnergyLedger::mindlin_work || member == &EnergyLedger::plastic_heat;
}

}  // namespace tdem::io
