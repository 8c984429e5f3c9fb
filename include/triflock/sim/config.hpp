// The resolved description of one flight: everything the simulator needs,
// with the defaults of scenario format 1 (docs/scenario-format.md) as in-class
// initialisers. Produced by triflock::scenario, read by triflock::sim.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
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
  double accel = 2.0;      // m/s², acceleration limit of the velocity-commanded algorithms (docs/baselines.md)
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

// The flocking algorithm a swarm flies (swarm.algorithm): the paper's EPBHA or
// one of the baselines of docs/baselines.md.
enum class SwarmAlgorithm : std::uint8_t { kEpbha = 0, kReynolds = 1, kOlfatiSaber = 2, kVasarhelyi = 3 };
inline constexpr int kSwarmAlgorithmCount = 4;
// the algorithms' names (index = SwarmAlgorithm), as the scenario writes them
inline constexpr const char* kSwarmAlgorithmNames[kSwarmAlgorithmCount] = {"epbha", "reynolds", "olfati-saber",
                                                                           "vasarhelyi"};
constexpr const char* SwarmAlgorithmName(SwarmAlgorithm algorithm) {
  return kSwarmAlgorithmNames[static_cast<int>(algorithm)];
}

struct SwarmDef {
  std::int32_t count = 0;
  Vec3 leader_start{0, 0, 1.2};
  double spacing = 1.0;          // m, I_d
  double half_angle_deg = 30;    // theta
  // UAVs 1..count-1 in order; empty = the lattice layout (core::LatticeFormation)
  std::vector<core::FormationLink> formation;
  double slot_tolerance = 0.25;  // m
  std::vector<Vec3> starts;      // empty = everyone starts on its slot
  SwarmAlgorithm algorithm = SwarmAlgorithm::kEpbha;
};

// Per-algorithm parameters (`algorithms.<name>`, docs/baselines.md): each one
// the scenario leaves out is the published default scaled to swarm.spacing and
// uav.speed, computed by the algorithm's own code (src/sim/baseline_params.cpp).
struct ReynoldsDef {
  std::optional<double> r_sep;        // m, separation range R_s
  std::optional<double> r_neighbour;  // m, neighbourhood range R
  std::optional<double> w_sep;        // separation weight
  std::optional<double> w_align;      // alignment weight
  std::optional<double> w_cohesion;   // cohesion weight
  std::optional<double> w_goal;       // goal-seeking weight
  std::optional<double> v_max;        // m/s
  std::optional<double> f_max;        // m/s², the steering limit of each term
  bool operator==(const ReynoldsDef&) const = default;
};

struct OlfatiSaberDef {
  std::optional<double> d;            // m, lattice spacing
  std::optional<double> r;            // m, interaction range
  std::optional<double> d_beta;       // m, obstacle distance
  std::optional<double> r_beta;       // m, obstacle interaction range
  std::optional<double> epsilon;      // sigma-norm parameter (in the paper's length unit, d/7)
  std::optional<double> h_alpha;      // bump function of the alpha-lattice
  std::optional<double> h_beta;       // bump function of the beta-agents
  std::optional<double> a;            // action function phi
  std::optional<double> b;
  std::optional<double> c1_alpha;     // gains
  std::optional<double> c2_alpha;
  std::optional<double> c1_beta;
  std::optional<double> c2_beta;
  std::optional<double> c1_gamma;
  std::optional<double> c2_gamma;
  bool operator==(const OlfatiSaberDef&) const = default;
};

struct VasarhelyiDef {
  std::optional<double> v_flock;      // m/s, self-propulsion toward the goal
  std::optional<double> v_max;        // m/s
  std::optional<double> r0_rep;       // m, repulsion range
  std::optional<double> p_rep;        // 1/s, repulsion gain
  std::optional<double> v_rep;        // m/s, largest repulsion
  std::optional<double> r0_frict;     // m, alignment (friction) braking-curve offset
  std::optional<double> p_frict;      // 1/s
  std::optional<double> a_frict;      // m/s²
  std::optional<double> v_frict;      // m/s, velocity difference always allowed
  std::optional<double> c_frict;      // friction coefficient
  std::optional<double> v_shill;      // m/s, shill agents' speed
  std::optional<double> r0_shill;     // m
  std::optional<double> p_shill;      // 1/s
  std::optional<double> a_shill;      // m/s²
  bool operator==(const VasarhelyiDef&) const = default;
};

struct AlgorithmsDef {
  ReynoldsDef reynolds;
  OlfatiSaberDef olfati_saber;
  VasarhelyiDef vasarhelyi;
  bool operator==(const AlgorithmsDef&) const = default;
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
  AlgorithmsDef algorithms;
};

}  // namespace triflock::sim
