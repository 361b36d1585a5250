#pragma once
// The registry of contact laws: one line per law in RegisteredLaws. A law's id is its place
// in the list; scenarios name it by its kName (`contact_law = "..."`). with_law(id, f) calls
// f.template operator()<Law>() for the law of that id, so the kernels are compiled for every
// registered law and chosen once per force evaluation.
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>

#include "tdem/contact/law_hertz_mindlin.hpp"
#include "tdem/contact/law_hooke_hysteresis.hpp"

namespace tdem {

template <class... Laws>
struct LawList {
  static constexpr int size = sizeof...(Laws);
};

/// Every law a scenario can select (the first is the default).
using RegisteredLaws = LawList<HertzMindlinLaw, HookeHysteresisLaw>;

namespace detail {
template <class... Laws>
constexpr bool all_laws(LawList<Laws...>) {
  return (ContactLaw<Laws> && ...);
}
static_assert(all_laws(RegisteredLaws{}), "a registered law does not meet ContactLaw");

template <class F, class... Laws>
decltype(auto) dispatch_law(int id, F&& f, LawList<Laws...>) {
  using R = decltype(f.template operator()<HertzMindlinLaw>());
  if constexpr (std::is_void_v<R>) {
    int k = 0;
    ((k++ == id ? (f.template operator()<Laws>(), true) : false) || ...);
  } else {
    R r{};
    int k = 0;
    ((k++ == id ? (r = f.template operator()<Laws>(), true) : false) || ...);
    return r;
  }
}
}  // namespace detail

/// Number of registered laws.
inline constexpr int kLawCount = RegisteredLaws::size;

/// Calls f.template operator()<Law>() for law `id` (0 <= id < kLawCount).
template <class F>
decltype(auto) with_law(int id, F&& f) {
  return detail::dispatch_law(id, std::forward<F>(f), RegisteredLaws{});
}

/// What the loader, the docs and the messages need of a law, without its type.
struct LawInfo {
  std::string_view name;
  std::span<const LawKey> keys;
  int history = 0;  ///< per-contact history doubles
};

inline LawInfo law_info(int id) {
  return with_law(id, []<class Law>() {
    return LawInfo{Law::kName, std::span<const LawKey>(Law::kKeys), Law::kHistory};
  });
}

/// law_id's message when the keys' values do not go together (and the key's index), else
/// empty.
inline std::string_view invalid_law_keys(int id, const double* values, int& key) {
  return with_law(id, [&]<class Law>() { return Law::invalid_keys(values, key); });
}

/// The id of the law named `name`, if one is registered.
inline std::optional<int> find_law(std::string_view name) {
  for (int id = 0; id < kLawCount; ++id)
    if (law_info(id).name == name) return id;
  return std::nullopt;
}

/// "\"hertz_mindlin\", \"hooke_hysteresis\"" for messages.
inline std::string law_names() {
  std::string s;
  for (int id = 0; id < kLawCount; ++id) {
    if (id > 0) s += ", ";
    s += '"';
    s += law_info(id).name;
    s += '"';
  }
  return s;
}

}  // namespace tdem
