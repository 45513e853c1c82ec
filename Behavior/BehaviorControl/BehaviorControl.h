#pragma once
#include "Behavior/Options/HeadScan.h"
#include "Behavior/Options/Navigate.h"
#include "Behavior/Options/SafeNavigateTo.h"
#include "Framework/Module.h"
#include "Representations/Behavior/ActivationGraph.h"

namespace cuefusion {

/// Parameters of BehaviorControl: one block per option.
struct BehaviorControlParameters {
  SafeNavigateToParameters navigate;
  HeadScanParameters head_scan;
  template <class V>
  void visit(V& v) {
    v("navigate", navigate);
    v("head_scan", head_scan);
  }
};

/// Runs the option graph once per cycle (root: Navigate) and provides what it decided: the
/// MotionRequest for the walker, the HeadRequest, the activation record and the status.
class BehaviorControl : public Module<BehaviorControlParameters> {
 public:
  Requires<FrameInfo> frame{this};
  Requires<RobotPose> pose{this};
  Requires<TrackedObstacles> obstacles{this};
  Provides<MotionRequest> motion_request{this};
  Provides<HeadRequest> head_request{this};
  Provides<ActivationGraph> activation{this};
  Provides<BehaviorStatus> status{this};

  void update(MotionRequest& out);
  void update(HeadRequest& out);
  void update(ActivationGraph& out);
  void update(BehaviorStatus& out);

 private:
  /// Runs the options once per cycle, whichever output is asked for first.
  void think();

  BehaviorWorld world_;
  MotionRequest motion_;
  HeadRequest head_;
  ActivationGraph graph_;
  BehaviorStatus status_;
  SafeNavigateTo safe_navigate_to_{world_, params.navigate};
  HeadScan head_scan_{world_, params.head_scan};
  Navigate root_{safe_navigate_to_, head_scan_};
  std::int64_t last_cycle_ = -1;
  bool ran_ = false;
};

}  // namespace cuefusion
