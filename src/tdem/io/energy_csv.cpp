#include "tdem/io/energy_csv.hpp"

#include <fmt/format.h>

#include "tdem/io/ledger_fields.hpp"

namespace tdem::io {

EnergyCsv::EnergyCsv() {
  m_text = "time";
  for (const auto& [name, member] : kLedgerFields) m_text += std::string(",") + name;
  m_text += ",total,closure_error\n";
}

void EnergyCsv::add(double time, const EnergyLedger& ledger, double initial_total) {
  m_text += fmt::format("{:.10g}", time);
  for (const auto& [name, member] : kLedgerFields)
    m_text += fmt::format(",{:.12g}", ledger.*member);
  const double total = ledger.total();
  m_text += fmt::format(",{:.12g},{:.6g}\n", total, total - initial_total);
  ++m_rows;
}

}  // namespace tdem::io
