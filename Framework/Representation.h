#pragma once
// Declares a plain data struct as a blackboard representation: gives it a name for
// configuration and error messages, and says whether it survives from cycle to cycle.

#include <string_view>

namespace cuefusion {

/// Compile-time facts about a representation type (specialised by CUEFUSION_REPRESENTATION).
template <class T>
struct RepresentationTraits;

template <class T>
concept Representation = requires {
  { RepresentationTraits<T>::name } -> std::convertible_to<std::string_view>;
  { RepresentationTraits<T>::persistent } -> std::convertible_to<bool>;
};

}  // namespace cuefusion

// Use both macros inside namespace cuefusion, after the struct, with its unqualified name.

/// Reset to T{} before its provider's update each cycle.
#define CUEFUSION_REPRESENTATION(T)              \
  template <>                                    \
  struct RepresentationTraits<T> {               \
    static constexpr std::string_view name = #T; \
    static constexpr bool persistent = false;    \
  }

/// Keeps its value across cycles; the provider updates it in place.
#define CUEFUSION_PERSISTENT_REPRESENTATION(T)   \
  template <>                                    \
  struct RepresentationTraits<T> {               \
    static constexpr std::string_view name = #T; \
    static constexpr bool persistent = true;     \
  }
