#pragma once
// Test helpers over every field of Settings (renderer/settings.h forEachSettingsField): the
// field count, guarded against a field added to Settings but not to the list, and a copy
// with one field changed.
#include <string>
#include <type_traits>

#include "renderer/settings.h"

namespace tcvol::test {

// The number of initialisers an aggregate takes (arrays count their elements, nested
// aggregates count one): grows by one with any field added to Settings or CameraParams.
struct AnyField {
  template <class T>
  operator T() const;
};
template <class T, class... A>
constexpr int aggregateArity() {
  if constexpr (requires { T{A{}..., AnyField{}}; }) return aggregateArity<T, A..., AnyField>();
  else return sizeof...(A);
}
// When one of these fails, a field was added: list it in forEachSettingsField (with its
// roles), then update the counts here and kSettingsFields.
static_assert(aggregateArity<CameraParams>() == 6, "CameraParams changed: update forEachSettingsField");
static_assert(aggregateArity<Settings>() == 27, "Settings changed: update forEachSettingsField");
// What forEachSettingsField visits: Settings' 27 initialisers with the camera's 6 fields
// one by one (+5) and background[3] as one (-2).
constexpr int kSettingsFields = 30;

template <class T>
void bump(T& v) {
  if constexpr (std::is_same_v<T, bool>) v = !v;
  else if constexpr (std::is_enum_v<T>) v = static_cast<T>((static_cast<int>(v) + 1) % 2);
  else if constexpr (std::is_integral_v<T>) v += 1;
  else if constexpr (std::is_floating_point_v<T>) v = v / 2 + 0.25;  // differs from every default here
  else if constexpr (std::is_array_v<T>) bump(v[0]);
  else if constexpr (std::is_same_v<T, ClipRegion>) v.lo.x = v.lo.x / 2 + 0.25;
  else static_assert(!sizeof(T), "a Settings field of a new type: say how to change it");
}

// `s` with field k (in forEachSettingsField order) changed; its name and roles out.
inline Settings withFieldChanged(Settings s, int k, std::string* name = nullptr, unsigned* roles = nullptr) {
  int i = 0;
  forEachSettingsField(s, [&](const char* n, auto& v, unsigned r) {
    if (i++ != k) return;
    bump(v);
    if (name) *name = n;
    if (roles) *roles = r;
  });
  return s;
}

inline int visitedSettingsFields() {
  Settings s;
  int n = 0;
  forEachSettingsField(s, [&](const char*, auto&, unsigned) { ++n; });
  return n;
}

}  // namespace tcvol::test
