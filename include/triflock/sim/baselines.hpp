// The baseline flocking algorithms (docs/baselines.md): Reynolds' boids,
// Olfati-Saber's Algorithm 3 and Vásárhelyi's 2018 flock, each as a pure
// function from one UAV's local view (its own position and velocity, its
// neighbours' beacons, its six proximity readings, its goal) to the velocity
// it asks for. BaselineSwarm (src/sim/baseline_swarm.cpp) flies them as
// velocity-commanded point masses (uav.speed, uav.accel).
//
// The parameters' defaults are the published values scaled to swarm.spacing
// and uav.speed; they are computed here and nowhere else (Resolve*).
#pragma once

#include <cstdint>
#include <memory>
#include <span>

#include "triflock/sim/config.hpp"

namespace triflock::sim {

class SwarmController;

// the nearest neighbours' beacons a baseline's UAV gets each step
inline constexpr std::int32_t kBaselineBeacons = 16;

// What a UAV knows of itself and of one neighbour (from its beacon).
struct FlockAgent {
  Vec3 position;  // m
  Vec3 velocity;  // m/s
};

// An obstacle point one of the six proximity sensors sees: the sensor's axis
// (a unit vector) and the reading, the distance from the UAV's centre.
struct ProximityPoint {
  Vec3 direction;
  double distance = 0;  // m
};

// --- Reynolds 1987, with a goal term (docs/baselines.md, "Reynolds")
struct ReynoldsParams {
  double r_sep = 0;        // m, R_s
  double r_neighbour = 0;  // m, R
  double w_sep = 1.5, w_align = 1.0, w_cohesion = 1.0, w_goal = 1.0;
  double v_max = 0;        // m/s
  double f_max = 0;        // m/s², each steering term's limit
};
ReynoldsParams ResolveReynolds(const WorldDef& def);
// The velocity asked for after one step of dt seconds.
Vec3 ReynoldsVelocity(const ReynoldsParams& p, const FlockAgent& self, std::span<const FlockAgent> neighbours,
                      std::span<const ProximityPoint> obstacles, Vec3 goal, double dt);

// --- Olfati-Saber 2006, Algorithm 3 (docs/baselines.md, "Olfati-Saber")
struct OlfatiSaberParams {
  double d = 0, r = 0, d_beta = 0, r_beta = 0;  // m
  double epsilon = 0.1, h_alpha = 0.2, h_beta = 0.9, a = 5, b = 5;
  double c1_alpha = 3, c2_alpha = 0, c1_beta = 20, c2_beta = 0, c1_gamma = 5, c2_gamma = 0;
};
OlfatiSaberParams ResolveOlfatiSaber(const WorldDef& def);
// The control input u (m/s²) of Algorithm 3: α-lattice, β-agents, γ-agent at `goal` (at rest).
Vec3 OlfatiSaberAcceleration(const OlfatiSaberParams& p, const FlockAgent& self,
                             std::span<const FlockAgent> neighbours, std::span<const ProximityPoint> obstacles,
                             Vec3 goal);
// the pieces, in the paper's length unit (d / 7 m), for tests
namespace olfati_saber {
double SigmaNorm(Vec3 z, double epsilon);
double Bump(double z, double h);
double Phi(double z, double a, double b);
double PhiAlpha(double z, double r_alpha, double d_alpha, double h, double a, double b);
}  // namespace olfati_saber

// --- Vásárhelyi et al. 2018 (docs/baselines.md, "Vásárhelyi")
struct VasarhelyiParams {
  double v_flock = 0, v_max = 0;
  double r0_rep = 0, p_rep = 0, v_rep = 0;
  double r0_frict = 0, p_frict = 0, a_frict = 0, v_frict = 0, c_frict = 0;
  double v_shill = 0, r0_shill = 0, p_shill = 0, a_shill = 0;
};
VasarhelyiParams ResolveVasarhelyi(const WorldDef& def);
// The braking curve D(r, a, p).
double VasarhelyiBraking(double r, double a, double p);
// The desired velocity: self-propulsion toward `goal`, repulsion, alignment
// with friction, and shill agents at the obstacle points and at the nearest
// point of each arena face (the arena is known, as robotsim's).
Vec3 VasarhelyiVelocity(const VasarhelyiParams& p, const FlockAgent& self, std::span<const FlockAgent> neighbours,
                        std::span<const ProximityPoint> obstacles, const ArenaDef& arena, Vec3 goal);

// m: the range within which a baseline's UAV uses its neighbours' beacons:
// beyond it no term of the algorithm acts (0 for EPBHA).
double BaselineInteractionRange(const WorldDef& def);
// m: within this distance of its goal a baseline's UAV has arrived
// (docs/baselines.md, "Arrival"): planner.accuracy alone, plus
// spacing * sqrt(n - 1) / 2 for a flock of n flying to one point.
double BaselineArrivalRadius(const WorldDef& def, std::int32_t flock_size);

// The algorithms' parameters as the scenario would write them: every
// parameter of the algorithm flown, its default where the scenario left it
// out (scenario.resolved.yaml).
AlgorithmsDef ResolvedAlgorithms(const WorldDef& def);

// s: a baseline's UAV commands the point `lookahead` ahead along its velocity
// at its speed (one step of flight); its beacon carries that point, from which
// its neighbours read its velocity
double BaselineLookahead(double dt);

// The baseline `algorithm` (not kEpbha) on every UAV.
std::unique_ptr<SwarmController> MakeBaselineSwarm(SwarmAlgorithm algorithm);

}  // namespace triflock::sim
