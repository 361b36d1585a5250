#pragma once
// The contact law of a [[material]] or [[material_pair]] and the keys that law declares
// (src/tdem/contact/contact_laws.hpp): `contact_law = "..."`, then each of its keys with the
// law's range; a key of another law is refused, naming the law it belongs to.
#include <array>
#include <optional>

#include "tdem/contact/law_limits.hpp"
#include "tdem/scenario/toml_reader.hpp"

namespace tdem::scenario {

/// Reads `contact_law` (fallback: the default law for a material, none for a pair) and the
/// keys of the law into values (NaN: not given). A material must give its law's required
/// keys; a pair may leave them to its materials. Returns the law id, or nullopt for a pair
/// that names none.
std::optional<int> read_contact_law(TableReader& r, bool pair,
                                    std::array<double, kLawKeys>& values);

/// The accepted values of contact_law, for messages and docs: "\"hertz_mindlin\", ...".
std::string contact_law_choices();

}  // namespace tdem::scenario
