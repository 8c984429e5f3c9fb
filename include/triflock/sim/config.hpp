// The resolved description of one flight: everything the simulator needs,
// with the defaults of scenario format 1 (docs/scenario-format.md) as in-class
// initialisers. Produced by triflock::scenario, read by triflock::sim.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "triflock/core/formation.hpp"
#include "triflock/core/types.hpp"

namespace triflock::sim {

using Vec3 = core::Vec3d;  // the world in double; the core in float (core::Vec3d)

struct Box {
  Vec3 min;  // m
  Vec3 max;  // m
};

struct SimSettings {
  double dt = 0.02;        // s, integration step
  double max_time = 300;   // s, not done by then = mission failed
};

struct ArenaDef {
  Vec3 min;                // m, a closed box whose faces are solid
  Vec3 max;
};

struct UavDef {
  double radius = 0.1;     // m, collision sphere
  double speed = 0.5;      // m/s
  double boost = 2.0;      // follower catch-up factor
};

struct SensorDef {
  double range = 0.5;      // m, S_d
  double fov_deg = 45;     // full apex angle of each cone
  double rate_hz = 0;      // 0 = every step
  bool detect_uavs = true; // other UAVs' spheres are seen
};

struct PlannerDef {
  double step = 0.1;                            // m, lattice step d
  std::array<double, 3> weights = {4, 2, 2};    // A, B, C
  double accuracy = 0.1;                        // m
  std::int32_t memory_kib = 8;                  // planning memory (docs/algorithm.md §12); 0: the paper's memoryless rules
};

struct CommsDef {
  double range = 30;       // m
  double latency = 0.0;    // s
  double loss = 0.0;       // probability a message is not received
  double beacon_hz = 0.0;  // position beacons to UAVs within 1 m (docs/algorithm.md §12); 0: none
};

struct SwarmDef {
  std::int32_t count = 0;
  Vec3 leader_start{0, 0, 1.2};
  double spacing = 1.0;          // m, I_d
  double half_angle_deg = 30;    // theta
  // UAVs 1..count-1 in order; empty = the lattice layout (core::LatticeFormation)
  std::vector<core::FormationLink> formation;
  double slot_tolerance = 0.25;  // m
  std::vector<Vec3> starts;      // empty = everyone starts on its slot
};

struct IndividualGoal {
  std::int32_t uav = 0;
  Vec3 goal;
};

struct MissionDef {
  std::vector<Vec3> waypoints;   // visited in order; the last is the team goal
  std::vector<IndividualGoal> individual;
};

struct UavFailure {
  std::int32_t uav = 0;
  double at = 0;           // s, when it stops flying: it lands straight down and stays
};

struct FaultsDef {
  double sensor_noise = 0;     // m, standard deviation added to each range reading
  double sensor_dropout = 0;   // probability that a reading is missing (reads as nothing)
  std::vector<UavFailure> uav_failures;
};

// What a run writes (docs/scenario-format.md, `output`; docs/report-data.md). The flight never
// depends on it: the simulator does not read this section.
enum class TrajectoryFormat : std::uint8_t { kCsv, kHdf5, kNone };

struct OutputDef {
  std::int32_t every = 1;                                // record the initial state and every K-th step
  TrajectoryFormat trajectory = TrajectoryFormat::kCsv;  // trajectory.csv, trajectory.h5 or none
  bool events = true;                                    // events.jsonl (left out when false)

  bool operator==(const OutputDef&) const = default;
};

struct WorldDef {
  std::string name;
  std::uint64_t seed = 1;
  SimSettings sim;
  ArenaDef arena;
  UavDef uav;
  SensorDef sensors;
  PlannerDef planner;
  CommsDef comms;
  SwarmDef swarm;
  MissionDef mission;
  std::vector<Box> obstacles;    // every shape expanded to boxes
  FaultsDef faults;
  OutputDef output;
};

}  // namespace triflock::sim
