#include "Framework/Blackboard.h"

namespace cuefusion {

Blackboard::Slot& Blackboard::slot(const RepresentationType& type) {
  auto [it, inserted] = slots_.try_emplace(type.type);
  if (inserted) {
    it->second.type = &type;
    it->second.current = type.create();
  }
  return it->second;
}

const void* Blackboard::previousValue(const RepresentationType& type) {
  Slot& s = slot(type);
  if (!s.previous) {
    s.previous = type.create();
    remembered_.push_back(&s);
  }
  return s.previous.get();
}

void Blackboard::rememberCycle() {
  for (Slot* s : remembered_) s->type->copy(s->previous.get(), s->current.get());
}

}  // namespace cuefusion
