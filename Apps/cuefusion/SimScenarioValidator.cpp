// check-config also loads every scenario's Sim2D scenario.yaml (Sim2D must not depend on Apps,
// so the registration lives here).
#include "Apps/Common/ConfigCheck.h"
#include "Sim2D/Scenario/ScenarioLoader.h"

CUEFUSION_SCENARIO_VALIDATOR(Sim2DScenario, cuefusion::sim2d::validateScenarioDirectory)
