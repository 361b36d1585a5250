#include "tdem/scenario/contact_law_keys.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "tdem/contact/contact_laws.hpp"

namespace tdem::scenario {

std::string contact_law_choices() {
  return law_names();
}

namespace {

/// The key's accepted range for the reader.
Range key_range(const LawKey& key) {
  Range range;
  range.lo = key.lo;
  range.lo_inclusive = !key.lo_open;
  range.hi = key.hi;
  range.hi_inclusive = true;
  range.symbol = std::string(key.symbol);
  return range;
}

/// Whether law `id` declares a key named `name`.
bool declares(int id, std::string_view name) {
  for (const LawKey& key : law_info(id).keys)
    if (key.name == name) return true;
  return false;
}

}  // namespace

std::optional<int> read_contact_law(TableReader& r, bool pair,
                                    std::array<double, kLawKeys>& values) {
  values.fill(NAN);
  std::optional<int> law;
  if (const auto name = r.optional_string("contact_law")) {
    law = find_law(*name);
    if (!law)
      r.fail("contact_law", fmt::format("\"{}\" is not a contact law; use one of {}", *name,
                                        contact_law_choices()));
  } else if (!pair) {
    law = 0;
  }
  const int id = law.value_or(-1);
  // keys of the other laws: refused with the law they belong to
  for (int other = 0; other < kLawCount; ++other) {
    if (other == id) continue;
    for (const LawKey& key : law_info(other).keys)
      if (!declares(id, key.name) && r.has(key.name))
        r.fail(key.name, fmt::format("belongs to contact_law = \"{}\"; this {} uses {}",
                                     law_info(other).name, pair ? "pair" : "material",
                                     id >= 0 ? fmt::format("\"{}\"", law_info(id).name)
                                             : std::string("its materials' law")));
  }
  if (id < 0) return law;
  const LawInfo info = law_info(id);
  for (std::size_t k = 0; k < info.keys.size(); ++k) {
    const LawKey& key = info.keys[k];
    const std::string name(key.name);
    const auto v = r.optional_number(name, key_range(key));
    if (v)
      values[k] = *v;
    else if (!pair && std::isnan(key.fallback))
      r.fail(name, fmt::format("is required with contact_law = \"{}\" ({} [{}], {})", info.name,
                               key.symbol, key.unit, key_range(key).describe()));
  }
  int bad = -1;
  if (const std::string_view why = invalid_law_keys(id, values.data(), bad); !why.empty())
    r.fail(std::string(info.keys[bad].name), std::string(why));
  return law;
}

}  // namespace tdem::scenario
