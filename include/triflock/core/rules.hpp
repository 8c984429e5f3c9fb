// The controller's rules: how its parameters follow from a scenario's values
// (docs/algorithm.md §2, §5, §7). The simulator calls these, and so would a
// firmware build, so both derive the same values from the same code.
// Freestanding: plain values in, plain values out.
#pragma once

#include <cstdint>

#include "triflock/core/controller.hpp"

namespace triflock::core {

// The scenario's values the controller's parameters follow from.
struct ScenarioValues {
  double step_m = 0.1;                  // planner.step (lattice step d)
  double weights[3] = {4.0, 2.0, 2.0};  // planner.weights
  double accuracy_m = 0.1;              // planner.accuracy
  double sensor_range_m = 0.5;          // sensors.range (S_d)
  double sensor_fov_deg = 45.0;         // sensors.fov_deg (full apex angle of a cone)
  double uav_radius_m = 0.1;            // uav.radius
  double speed_mps = 0.5;               // uav.speed
  double boost = 2.0;                   // uav.boost
  double spacing_m = 1.0;               // swarm.spacing (I_d)
  double half_angle_deg = 30.0;         // swarm.half_angle_deg (theta)
  double slot_tolerance_m = 0.25;       // swarm.slot_tolerance
};

// The parameters every UAV of a flight shares: the scenario's values and the
// clearance (1.5 radii), block distance and keep-out derived from them. The
// fields of one UAV, its team and its mission keep ControllerParams' defaults.
ControllerParams DeriveControllerParams(const ScenarioValues& v);

// m, the least distance a move may leave to what a sensor sees: 1.5 UAV radii
// (ControllerParams::clearance_m; the reference paths of generated worlds keep it too).
inline double ClearanceFor(double uav_radius_m) { return 1.5 * uav_radius_m; }

// m, one altitude layer of a narrow passage: a whole number of lattice steps
// of at least the clearance (0 when the formation has no rows).
double LayerHeight(const ScenarioValues& v);

// The passage layer of a slot `slot_y` m lateral of its team leader, a whole
// number (adjacent slots of a row differ by one); the UAV's layer offset is
// PlanLayer * LayerHeight.
float PlanLayer(const ScenarioValues& v, double slot_y);

// s, when a team leader sets off when its followers start away from their
// slots: starts[i] is UAV i's start, leader_start + slots[i] its slot, for
// i in [1, count) (0 when they start on them: the assembly time).
double TeamDepartTime(const ScenarioValues& v, Vec3d leader_start, const Vec3d* slots, const Vec3d* starts,
                      std::int32_t count);

}  // namespace triflock::core
