#pragma once
// Sizes that every contact law fits in (contact_law.hpp), shared with the material table.

namespace tdem {

/// The most per-contact history doubles a law may keep (beside the tangential spring).
inline constexpr int kLawHistory = 2;
/// The most constants per material pair a law may use.
inline constexpr int kLawConstants = 6;
/// The most material keys a law may declare.
inline constexpr int kLawKeys = 6;

}  // namespace tdem
