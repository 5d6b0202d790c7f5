#pragma once
/// \file
/// The JSON summary of a run (what walk-sim writes next to the CSV log).
///
/// Keys: scenario, name, robot (the robot file actually used, absolute), robot_found_in (where it
/// was found, scenario.hpp), seed, status (completed | fell | diverged | controller_failed),
/// fell, fall_time, message, duration (simulated, s), steps, time_step, control_rate,
/// wall_time (s), real_time_factor, solver_messages, final_base_position, final_com,
/// max_com_displacement (horizontal, m), max_base_tilt (rad), log, then the scores of
/// RunResult (simulation.hpp): survived (completed, not fallen, nothing but the feet touched
/// the terrain), non_foot_contact, non_foot_contact_time (s, -1 if none),
/// non_foot_contact_body (link name, empty if none), torque_rms (N m), final_com_displacement
/// (horizontal, m), base_tilt_rms (rad), initial_com ([x, y, z], m), total_mass (kg, of the
/// simulated robot), settle_tolerance (m), initial_support_polygon (list of [x, y], m,
/// counter-clockwise; the robot's terrain contacts after 50 steps) and disturbances (one
/// {start, end, com_offset_at_end, max_com_offset, settle_time} per push, scenario order; s
/// and m, -1 where undefined).

#include <string>

#include "walk/sim/scenario.hpp"
#include "walk/sim/simulation.hpp"

namespace walk::sim {

/// The summary as JSON text (pretty-printed, keys in the order above). `extra_json`, if not
/// empty, is a JSON object whose members are appended at the top level (scores of a program's
/// own, e.g. walk-sim's `walking`); walk::Error if it is not a JSON object.
std::string summaryJson(const Scenario& scenario, const RunResult& result,
                        const std::string& log_path, const std::string& extra_json = "");

}  // namespace walk::sim
