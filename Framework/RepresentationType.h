#pragma once
// Type-erased handling of representations so the blackboard and scheduler can work with
// names while modules keep typed access.

#include <memory>
#include <string_view>
#include <typeindex>

#include "Framework/Representation.h"

namespace cuefusion {

/// What the framework needs to create, reset and copy one representation type.
struct RepresentationType {
  std::type_index type;
  std::string_view name;
  bool persistent;
  std::shared_ptr<void> (*create)();
  void (*reset)(void*);
  void (*copy)(void* destination, const void* source);
};

/// The (immutable) type descriptor of T.
template <Representation T>
const RepresentationType& representationType() {
  static const RepresentationType type{typeid(T),
                                       RepresentationTraits<T>::name,
                                       RepresentationTraits<T>::persistent,
                                       [] { return std::shared_ptr<void>(std::make_shared<T>()); },
                                       [](void* value) { *static_cast<T*>(value) = T{}; },
                                       [](void* destination, const void* source) {
                                         *static_cast<T*>(destination) =
                                             *static_cast<const T*>(source);
                                       }};
  return type;
}

}  // namespace cuefusion
