#pragma once
// Particle data files: CSV with a header, and LAMMPS/LIGGGHTS text dumps (docs/INPUT.md).
#include "tdem/scenario/scenario.hpp"

namespace tdem::scenario {

/// Appends the rows of block `block`'s CSV file. Throws InputError naming file:line.
void read_csv_particles(Scenario& s, int block);

/// Appends the atoms of the last timestep of block `block`'s LAMMPS dump.
void read_lammps_dump_particles(Scenario& s, int block);

}  // namespace tdem::scenario
