#pragma once
#include "Behavior/Options/HeadScan.h"
#include "Behavior/Options/SafeNavigateTo.h"

namespace cuefusion {

/// States of Navigate.
enum class NavigateState { navigate };

/// The root option: SafeNavigateTo for the body, then HeadScan for the head.
class Navigate : public StateOption<NavigateState> {
 public:
  Navigate(SafeNavigateTo& body, HeadScan& head)
      : StateOption("Navigate", {"navigate"}), body_(body), head_(head) {}

 private:
  std::optional<NavigateState> next() override { return std::nullopt; }
  void action(OptionCycle& cycle) override {
    call(body_, cycle);
    call(head_, cycle);
  }
  SafeNavigateTo& body_;
  HeadScan& head_;
};

}  // namespace cuefusion
