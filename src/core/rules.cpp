// The controller's rules: its parameters from a scenario's values
// (include/triflock/core/rules.hpp; docs/algorithm.md §2, §5, §7).
#include "triflock/core/rules.hpp"

#include <cmath>

namespace triflock::core {

namespace {
double Clearance(const ScenarioValues& v) { return ClearanceFor(v.uav_radius_m); }
// m, the lateral pitch of a lattice row (0: no rows)
double RowPitch(const ScenarioValues& v) { return 2.0 * v.spacing_m * std::sin(v.half_angle_deg * kPiD / 180.0); }
}  // namespace

constexpr Real R(double v) { return static_cast<Real>(v); }  // set-up in double, rounded once

ControllerParams DeriveControllerParams(const ScenarioValues& v) {
  ControllerParams p;
  p.step_m = R(v.step_m);
  for (int k = 0; k < 3; ++k) p.weights[k] = R(v.weights[k]);
  p.accuracy_m = R(v.accuracy_m);
  p.sensor_range_m = R(v.sensor_range_m);
  p.clearance_m = R(Clearance(v));
  // blocked below the distance at which a seen point could pass closer than
  // the clearance: on the axis after one step, or at the cone's edge abeam
  const double sin_half = std::sin(v.sensor_fov_deg * 0.5 * kPiD / 180.0);
  p.block_distance_m = R(std::fmax(v.step_m + Clearance(v), Clearance(v) / sin_half));
  p.keep_out_m = p.clearance_m;
  p.speed_mps = R(v.speed_mps);
  p.boost = R(v.boost);
  p.spacing_m = R(v.spacing_m);
  p.slot_tolerance_m = R(v.slot_tolerance_m);
  return p;
}

double LayerHeight(const ScenarioValues& v) {
  return RowPitch(v) > 0.0 ? v.step_m * std::ceil(Clearance(v) / v.step_m - 1e-9) : 0.0;
}

float PlanLayer(const ScenarioValues& v, double slot_y) {
  const double row_pitch = RowPitch(v);
  return row_pitch > 0.0 ? static_cast<float>(std::round(2.0 * slot_y / row_pitch)) : 0.0f;
}

double TeamDepartTime(const ScenarioValues& v, Vec3d leader_start, const Vec3d* slots, const Vec3d* starts,
                      std::int32_t count) {
  // the team leader waits for followers to assemble: twice the longest
  // Manhattan way to a slot at the UAVs' speed, plus 2 s (docs/algorithm.md §5)
  double depart = 0.0;
  for (std::int32_t i = 1; i < count; ++i) {
    const Vec3d d = (leader_start + slots[i]) - starts[i];
    const double manhattan = std::fabs(d.x) + std::fabs(d.y) + std::fabs(d.z);
    const double t = 2.0 * manhattan / v.speed_mps + 2.0;
    depart = depart < t ? t : depart;
  }
  return depart;
}

}  // namespace triflock::core
