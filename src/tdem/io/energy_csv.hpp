#pragma once
// energy.csv: one row per sample, columns time [s], every EnergyLedger account [J], total
// [J] and closure_error = total - total at setup [J].
#include <string>

#include "tdem/sim/energy_ledger.hpp"

namespace tdem::io {

class EnergyCsv {
 public:
  EnergyCsv();
  /// Appends a row; initial_total [J] is the ledger total at setup.
  void add(double time, const EnergyLedger& ledger, double initial_total);
  const std::string& text() const { return m_text; }
  long rows() const { return m_rows; }
  template <class Archive>
  void persist(Archive& ar) {
    ar(m_text, m_rows);
  }

 private:
  std::string m_text;
  long m_rows = 0;
};

}  // namespace tdem::io
