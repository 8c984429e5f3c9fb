// The field's swarm metrics (SwarmLab's safety, order, union, connectivity,
// obstacle safety; Vásárhelyi's φ terms and fitness), measured from outside
// after each step on the UAV grid: only pairs within the neighbour range are
// visited, never all pairs. The choices the formulas leave open (ranges,
// contact distances, fitness constants, failed UAVs, N = 1) are those of
// docs/metrics.md.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "parallel.hpp"
#include "swarm_state.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"
#include "uav_grid.hpp"

namespace triflock::sim {

// What the formulas leave open, fixed for a world (docs/metrics.md).
struct SwarmMetricParams {
  double neighbour_range_m = 1.5;  // the neighbour graph: flying UAVs' centres within this of each other
  double contact_m = 0.2;          // two UAVs in contact: centres closer than this (2 uav.radius)
  double box_contact_m = 0.1;      // a UAV touches a box: centre closer than this (uav.radius)
  Box inside;                      // where a centre touches no arena face: the arena shrunk by uav.radius
  double still_mps = 0.005;        // slower than this a UAV has no heading (its unit velocity is 0)
  std::int32_t lambda_period_steps = 50;  // λ2 is estimated every this many steps (1 s of flight)
  std::int32_t obstacles = 0;      // boxes (every shape expanded)
  double swarm_size = 1.0;         // N of the fitness terms F_disc and F_cluster (swarm.count)
  double v_flock = 0.5;            // m/s, the speed the fitness asks for (uav.speed)
  double v_tol = 0.125;            // m/s, F_speed's tolerance (v_flock / 4)
  double a_tol = 3e-5;             // F_coll's tolerance (a share of pairs)
  double r_tol = 1.0;              // m, F_wall's tolerance (swarm.spacing)
};
SwarmMetricParams SwarmMetricParamsOf(const World& world);

// Vásárhelyi's transfer functions and fitness (docs/metrics.md): F1 rises
// from 0 at phi0 - d to 1 at phi0, F2 is a Gaussian of width sigma, F3 = a² / (phi + a)².
double FitnessF1(double phi, double phi0, double d);
double FitnessF2(double phi, double sigma);
double FitnessF3(double phi, double a);
// The product of the six F terms of phi's φ values (phi.fitness is not read).
double SwarmFitness(const SwarmFigures& phi, const SwarmMetricParams& params);

// Scratch of AlgebraicConnectivity, kept between calls (no allocation once big enough).
struct LanczosWorkspace {
  std::vector<double> q, q_prev, w;  // n each: the three vectors of the recurrence
  std::vector<double> alpha, beta;   // the tridiagonal, at most kLanczosSteps each
};
// Lanczos steps of AlgebraicConnectivity (docs/metrics.md).
constexpr int kLanczosSteps = 64;
// λ2, the second smallest eigenvalue of the Laplacian of an undirected graph
// of n = offsets.size() - 1 nodes given as adjacency lists (node k's
// neighbours are neighbours[offsets[k] .. offsets[k + 1]), each edge listed
// from both ends): at most kLanczosSteps steps of the three-term Lanczos
// recurrence on the complement of the constant vector (every vector deflated
// against it), from a fixed start, so the result is deterministic; the
// smallest eigenvalue of the tridiagonal by bisection. O(n) memory (three
// vectors). 0 for fewer than two nodes.
double AlgebraicConnectivity(std::span<const std::int32_t> offsets, std::span<const std::int32_t> neighbours,
                             LanczosWorkspace& workspace);

class SwarmMetrics {
 public:
  explicit SwarmMetrics(const World& world);

  // the positions the first step's velocities are measured from (the
  // constructor takes the world's starts)
  void SetPrevious(const SwarmState& state);
  // One step's values at the positions state.x, y, z (the grid built at
  // them): velocities over the step just flown, the neighbour graph and its
  // components; `box_contacts` (UAV, box) pairs in contact, from the observer.
  void Observe(ThreadPool& pool, const SwarmState& state, const UavGrid& grid, std::int64_t step,
               std::int64_t box_contacts);

  const SwarmFigures& step_values() const { return step_; }
  // time averages over the steps observed, and the fitness of those averages
  SwarmFigures Averages() const;
  const SwarmMetricParams& params() const { return params_; }
  double seconds() const { return seconds_; }

 private:
  // one fixed block of UAVs' sums (blocks, not threads: the same sums for any thread count)
  struct alignas(64) BlockSums {
    double speed = 0.0;   // m/s, over flying UAVs
    double wall = 0.0;    // m, distances outside the arena
    double order = 0.0;   // per-UAV mean heading alignment with its neighbours
    double corr = 0.0;    // v̂_i · v̂_j over ordered neighbour pairs
    std::int64_t neighbour_links = 0;  // ordered neighbour pairs
    std::int32_t flying = 0;
    std::int32_t lonely = 0;           // flying UAVs without a neighbour
  };
  // what one thread's rows of the pair sweep found (integers: any order)
  struct alignas(64) StripeSums {
    std::int64_t contacts = 0;  // unordered pairs in contact
  };
  void Slots(const UavGrid& grid, std::size_t first, std::size_t last);
  void Headings(const SwarmState& state, std::size_t block);
  void Sweep(const SwarmState& state, const UavGrid& grid, std::int64_t first_row, std::int64_t last_row,
             bool parallel, StripeSums& out);
  void ListedPairs(const SwarmState& state, const UavGrid& grid, StripeSums& out);
  void Reduce(const SwarmState& state, std::size_t block);
  double Connectivity(const SwarmState& state, const UavGrid& grid, std::int32_t flying);

  const World& world_;
  SwarmMetricParams params_;
  std::vector<double> prev_x_, prev_y_, prev_z_;  // m, per UAV: the positions of the last step
  std::vector<std::int32_t> slot_;                // per UAV: its slot in the grid's cell order
  // per slot (the grid's cell order, so that a run of cells is a run of
  // memory), all that a pair of neighbours reads and writes at each end in one
  // 32-byte record (one cache line for both halves of a pair's work, not five)
 public:  // (for the field views of swarm_metrics.cpp)
  struct alignas(32) Slot {
    float x, y, z;        // unit velocity over the last step (0: still or failed)
    std::uint32_t live;   // 1: flying
    double align;         // Σ_j v̂_i · v̂_j over the neighbours, in slot order
    std::int32_t links;   // neighbours
    std::int32_t parent;  // union-find forest of the neighbour graph (root: the least slot)
  };

 private:
  std::vector<Slot> slots_;
  std::vector<std::int32_t> size_;                // per root, its component's size
  std::vector<BlockSums> blocks_;
  std::vector<StripeSums> stripes_;               // one per thread
  // λ2 of the last estimate, held between estimates while the graph stays connected
  double lambda_ = 0.0;
  bool lambda_held_ = false;
  std::vector<std::int32_t> compact_, offsets_, adjacency_;  // the graph for the estimate
  LanczosWorkspace lanczos_;
  SwarmFigures step_;
  SwarmFigures sums_;       // of the per-step values (from 0)
  std::int64_t steps_ = 0;  // observed
  double seconds_ = 0.0;
};

}  // namespace triflock::sim
