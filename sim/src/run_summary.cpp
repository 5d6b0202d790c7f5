#include "walk/sim/run_summary.hpp"

#include <nlohmann/json.hpp>

#include "walk/core/error.hpp"

namespace walk::sim {

std::string summaryJson(const Scenario& scenario, const RunResult& r,
                        const std::string& log_path, const std::string& extra_json) {
  nlohmann::ordered_json j;
  j["scenario"] = scenario.path;
  j["name"] = scenario.name;
  j["robot"] = scenario.setup.robot.urdf;
  j["robot_found_in"] = scenario.robot_found_in;
  j["seed"] = scenario.setup.seed;
  j["status"] = runStatusName(r.status);
  j["fell"] = r.fell;
  j["fall_time"] = r.fall_time;
  j["message"] = r.message;
  j["duration"] = r.simulated_time;
  j["steps"] = r.steps;
  j["time_step"] = scenario.setup.world.time_step;
  j["control_rate"] = scenario.setup.run.control_rate;
  j["wall_time"] = r.wall_time;
  j["real_time_factor"] = r.real_time_factor;
  j["solver_messages"] = r.solver_messages;
  j["final_base_position"] = {r.final_base_position.x(), r.final_base_position.y(),
                              r.final_base_position.z()};
  j["final_com"] = {r.final_com.x(), r.final_com.y(), r.final_com.z()};
  j["max_com_displacement"] = r.max_com_displacement;
  j["max_base_tilt"] = r.max_base_tilt;
  j["log"] = log_path;
  // Scoring (simulation.hpp): survival, non-foot contact, ground-truth metrics.
  j["survived"] = r.survived;
  j["non_foot_contact"] = r.non_foot_contact;
  j["non_foot_contact_time"] = r.non_foot_contact_time;
  j["non_foot_contact_body"] = r.non_foot_contact_body;
  j["torque_rms"] = r.torque_rms;
  j["final_com_displacement"] = r.final_com_displacement;
  j["base_tilt_rms"] = r.base_tilt_rms;
  j["initial_com"] = {r.initial_com.x(), r.initial_com.y(), r.initial_com.z()};
  j["total_mass"] = r.total_mass;
  j["settle_tolerance"] = scenario.setup.run.settle_tolerance;
  nlohmann::ordered_json polygon = nlohmann::ordered_json::array();
  for (const Eigen::Vector2d& v : r.initial_support_polygon) polygon.push_back({v.x(), v.y()});
  j["initial_support_polygon"] = polygon;
  nlohmann::ordered_json pushes = nlohmann::ordered_json::array();
  for (const DisturbanceScore& d : r.disturbances) {
    nlohmann::ordered_json e;
    e["start"] = d.start;
    e["end"] = d.end;
    e["com_offset_at_end"] = d.com_offset_at_end;
    e["max_com_offset"] = d.max_com_offset;
    e["settle_time"] = d.settle_time;
    pushes.push_back(e);
  }
  j["disturbances"] = pushes;
  if (!extra_json.empty()) {
    const auto extra = nlohmann::ordered_json::parse(extra_json, nullptr, false);
    if (!extra.is_object()) throw Error("run summary: extra fields are not a JSON object");
    for (const auto& [key, value] : extra.items()) j[key] = value;
  }
  return j.dump(2) + "\n";
}

}  // namespace walk::sim
