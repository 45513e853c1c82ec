#include "Sim2D/Output/RunSummary.h"

#include <cmath>

namespace cuefusion::sim2d {

namespace {
/// JSON has no infinity: null stands for "nothing to measure".
nlohmann::json finiteOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nullptr; }
}  // namespace

nlohmann::json runOutcome(const Simulator& sim, const std::string& scenario_name) {
  using nlohmann::json;
  json robots = json::array();
  const auto& scenario = sim.scenario();
  for (std::size_t i = 0; i < sim.records().size(); ++i) {
    const RobotRecord& r = sim.records()[i];
    const RobotSettings& settings = scenario.robots[i];
    json contacts = json::array();
    for (const auto& c : r.contacts)
      contacts.push_back({{"time_s", c.time_s},
                          {"partner", entityKindName(c.partner.kind)},
                          {"partner_id", c.partner.id}});
    json reached = nullptr;
    if (settings.has_target)
      reached = firstTimeInside(r, settings.target, scenario.duration_s) >= 0.0;
    const Pose2D final_pose = r.trajectory.back().pose;
    robots.push_back(
        {{"id", r.id},
         {"team", r.team},
         {"controller", settings.controller.type},
         {"collisions", r.collisions()},
         {"ball_contacts", r.ballContacts()},
         {"min_clearance_m", finiteOrNull(r.min_clearance_m)},
         {"path_length_m", r.path_length_m},
         {"reached_target", reached},
         {"final_pose",
          {final_pose.translation_m.x(), final_pose.translation_m.y(), final_pose.rotation_rad}},
         {"contacts", contacts}});
  }
  json predicates = json::array();
  bool passed = true;
  for (const auto& p : sim.evaluatePredicates()) {
    passed = passed && p.passed;
    predicates.push_back({{"type", p.predicate.type},
                          {"robot", p.predicate.robot},
                          {"passed", p.passed},
                          {"detail", p.detail}});
  }
  return {
      {"scenario", scenario_name}, {"seed", scenario.seed},         {"sim_time_s", sim.time_s()},
      {"cycles", sim.cycle()},     {"camera", sim.cameraEnabled()}, {"passed", passed},
      {"robots", robots},          {"predicates", predicates},
  };
}

nlohmann::json runSummary(const Simulator& sim, const std::string& scenario_name,
                          double wall_time_s) {
  nlohmann::json summary = runOutcome(sim, scenario_name);
  summary["wall_time_s"] = wall_time_s;
  summary["realtime_factor"] =
      wall_time_s > 0.0 ? nlohmann::json(sim.time_s() / wall_time_s) : nlohmann::json(nullptr);
  return summary;
}

nlohmann::json groundTruthJson(const GroundTruth& truth) {
  using nlohmann::json;
  json obstacles = json::array();
  for (const auto& o : truth.obstacles) {
    json entry{{"id", o.id},
               {"is_robot", o.is_robot},
               {"position_m", {o.position_m.x(), o.position_m.y()}},
               {"velocity_mps", {o.velocity_mps.x(), o.velocity_mps.y()}},
               {"distance_m", o.distance_m},
               {"bearing_rad", o.bearing_rad},
               {"in_view", o.in_view}};
    if (o.in_view) {
      entry["box_px"] = {o.box_x_px, o.box_y_px, o.box_width_px, o.box_height_px};
      entry["visible_fraction"] = o.visible_fraction;
    }
    obstacles.push_back(entry);
  }
  return {{"robot_pose",
           {truth.robot_pose.translation_m.x(), truth.robot_pose.translation_m.y(),
            truth.robot_pose.rotation_rad}},
          {"obstacles", obstacles}};
}

}  // namespace cuefusion::sim2d
