#pragma once
#include <memory>
#include <typeindex>
#include <unordered_map>
#include <vector>

#include "Framework/RepresentationType.h"

namespace cuefusion {

/// Type-keyed store of one robot's representations, this cycle's and last cycle's values.
/// Owned by one cognition instance; two instances never share a blackboard.
class Blackboard {
 public:
  /// One representation's storage.
  struct Slot {
    const RepresentationType* type = nullptr;
    std::shared_ptr<void> current;
    std::shared_ptr<void> previous;  ///< only allocated when someone Uses it
  };

  /// This cycle's value of T, created (value-initialised) on first access.
  template <Representation T>
  T& get() {
    return *static_cast<T*>(slot(representationType<T>()).current.get());
  }
  /// Last cycle's value of T (as it was at the end of the previous cycle).
  template <Representation T>
  const T& previous() {
    return *static_cast<const T*>(previousValue(representationType<T>()));
  }
  [[nodiscard]] bool contains(std::type_index type) const { return slots_.contains(type); }

  Slot& slot(const RepresentationType& type);
  const void* previousValue(const RepresentationType& type);
  /// Copies each current value into its previous value (end of cycle), where one is kept.
  void rememberCycle();

 private:
  std::unordered_map<std::type_index, Slot> slots_;
  std::vector<Slot*> remembered_;  ///< slots with a previous value, in creation order
};

}  // namespace cuefusion
