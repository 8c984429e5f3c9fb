#include "triflock/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "observer.hpp"
#include "obstacle_index.hpp"
#include "parallel.hpp"
#include "beacons.hpp"
#include "radio.hpp"
#include "sensing.hpp"
#include "swarm_state.hpp"
#include "uav_grid.hpp"

namespace triflock::sim {

using core::Mode;

namespace {

// UAVs sensed, controlled and integrated together: the block's controller
// inputs and outputs stay in the core's caches between the three passes
constexpr std::size_t kBlock = 256;

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point from, Clock::time_point to) { return std::chrono::duration<double>(to - from).count(); }

}  // namespace

SwarmState::SwarmState(const World& world) {
  const auto n = static_cast<std::size_t>(world.count);
  x.resize(n);
  y.resize(n);
  z.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 start = world.Start(static_cast<std::int32_t>(i));
    x[i] = start.x;
    y[i] = start.y;
    z[i] = start.z;
  }
  next_x.resize(n);
  next_y.resize(n);
  next_z.resize(n);
  mode.assign(n, Mode::kWait);
  following.assign(n, 0);
  leader.resize(n);
  slot_side.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const core::FormationLink link = world.Link(static_cast<std::int32_t>(i));
    leader[i] = link.leader;
    slot_side[i] = static_cast<std::uint8_t>(link.side);
    if (leader[i] >= 0) {
      following[i] = 1;
      ++follower_count;
    }
  }
  flags.assign(n, 0);
  failed.assign(n, 0);
  if (!world.failures.empty()) landing_z.assign(n, 0.0);
}

// The stages of a step and the data they share: the swarm's state and the
// observer's hints to the next step's sensing.
struct Simulation::Stages {
  Stages(const World& world, int threads, std::size_t block_size)
      : block(block_size),
        pool(threads),
        state(world),
        hints(static_cast<std::size_t>(world.count)),
        sensing(world, pool.size()),
        radio(world, pool.size()),
        beacons(world, pool.size()),
        grid(world, pool.size()),
        observer(world, pool.size()),
        blocks(static_cast<std::size_t>(pool.size())) {
    for (Block& b : blocks) {
      b.inputs.resize(block);
      b.outputs.resize(block);
      if (beacons.enabled()) b.heard.resize(block * static_cast<std::size_t>(beacons.capacity()));
    }
    failing_now.reserve(world.failures.size());
  }

  std::size_t block;  // UAVs sensed, controlled and integrated together: kBlock, or all (WholeSwarm)
  ThreadPool pool;
  SwarmState state;
  SensingHints hints;  // left by the observer (and pair sweep) for the next step's sensing
  Sensing sensing;
  Radio radio;
  Beacons beacons;
  UavGrid grid;
  Observer observer;
  // one thread's block of controller inputs and outputs, and the time it spent
  struct alignas(64) Block {
    std::vector<core::ControllerInput> inputs;    // block
    std::vector<core::ControllerOutput> outputs;  // block
    std::vector<core::Beacon> heard;              // block x core::kMaxBeacons, with beacons
    double sense = 0.0, control = 0.0, integrate = 0.0;  // s, since the start
  };
  std::vector<Block> blocks;  // one per thread
  // faults.uav_failures: the next to start, and the UAVs failing at this step
  std::size_t next_failure = 0;
  std::vector<std::int32_t> failing_now;
  std::vector<std::int32_t> asked_to_fail;  // Fail(): at the next step
  // set_kinematics_record: count x 3 each, at fixed addresses (empty: off)
  std::vector<double> recorded_position;
  std::vector<double> recorded_velocity;
};

Simulation::Simulation(const World& world, int threads, std::unique_ptr<SwarmController> controller)
    : world_(world), controller_(controller ? std::move(controller) : MakeSwarmController(world)) {
  // steps are counted in 32 bits per UAV (scenario format 1 allows 1e9)
  if (world.max_steps > std::numeric_limits<std::int32_t>::max()) {
    throw std::invalid_argument("sim.max_time / sim.dt: at most 2^31 - 1 steps");
  }
  // a controller that decides for the whole swarm at once flies it on one thread, in one block
  const bool whole = controller_->WholeSwarm();
  stages_ = std::make_unique<Stages>(world, whole ? 1 : threads,
                                     whole ? std::max<std::size_t>(1, static_cast<std::size_t>(world.count)) : kBlock);
  // the swarm metrics' neighbour pairs, found by the contact sweep where it can
  const SwarmMetricParams p = SwarmMetricParamsOf(world_);
  stages_->grid.ListNeighbours(p.neighbour_range_m);
  controller_->Init(world_);
}

Simulation::~Simulation() = default;

int Simulation::threads() const { return stages_->pool.size(); }
const std::vector<double>& Simulation::x() const { return stages_->state.x; }
const std::vector<double>& Simulation::y() const { return stages_->state.y; }
const std::vector<double>& Simulation::z() const { return stages_->state.z; }
const std::vector<core::Mode>& Simulation::modes() const { return stages_->state.mode; }
const std::vector<std::uint8_t>& Simulation::sensor_bits() const { return stages_->sensing.bits(); }
const std::vector<std::uint8_t>& Simulation::following() const { return stages_->state.following; }
const std::vector<std::int32_t>& Simulation::leaders() const { return stages_->state.leader; }
const StepSummary& Simulation::last_summary() const { return stages_->observer.summary(); }
const std::vector<Event>& Simulation::events() const { return stages_->observer.events(); }
void Simulation::set_swarm_metrics(bool on) {
  stages_->observer.set_swarm_metrics(on);
  const SwarmMetricParams p = SwarmMetricParamsOf(world_);
  stages_->grid.ListNeighbours(on ? p.neighbour_range_m : 0.0);
}
bool Simulation::MissionAccomplished() const { return stages_->observer.MissionAccomplished(stages_->state); }

void Simulation::Fail(std::int32_t uav) {
  if (uav < 0 || uav >= world_.count) throw std::out_of_range("no UAV " + std::to_string(uav));
  SwarmState& st = stages_->state;
  if (st.landing_z.empty()) st.landing_z.assign(static_cast<std::size_t>(world_.count), 0.0);
  stages_->asked_to_fail.push_back(uav);
}

void Simulation::set_kinematics_record(bool on) {
  Stages& s = *stages_;
  if (!on) {
    s.recorded_position = {};
    s.recorded_velocity = {};
    return;
  }
  if (!s.recorded_position.empty()) return;
  const auto n = static_cast<std::size_t>(world_.count);
  s.recorded_position.resize(3 * n);
  s.recorded_velocity.assign(3 * n, 0.0);
  RecordKinematics(false);
}

const double* Simulation::recorded_positions() const {
  return stages_->recorded_position.empty() ? nullptr : stages_->recorded_position.data();
}
const double* Simulation::recorded_velocities() const {
  return stages_->recorded_velocity.empty() ? nullptr : stages_->recorded_velocity.data();
}

void Simulation::RecordKinematics(bool stepped) {
  // after the swap of a step the next-position arrays still hold the positions
  // before it (until the UAV grid's Build reuses them)
  SwarmState& st = stages_->state;
  double* p = stages_->recorded_position.data();
  double* v = stages_->recorded_velocity.data();
  const double inv_dt = 1.0 / world_.def.sim.dt;
  const auto n = static_cast<std::size_t>(world_.count);
  for (std::size_t i = 0; i < n; ++i) {
    p[3 * i] = st.x[i];
    p[3 * i + 1] = st.y[i];
    p[3 * i + 2] = st.z[i];
    if (stepped) {
      v[3 * i] = (st.x[i] - st.next_x[i]) * inv_dt;
      v[3 * i + 1] = (st.y[i] - st.next_y[i]) * inv_dt;
      v[3 * i + 2] = (st.z[i] - st.next_z[i]) * inv_dt;
    }
  }
}

void Simulation::Step() {
  if (finished_) return;
  Stages& s = *stages_;
  s.observer.BeginStep();
  if (step_ == 0) s.grid.Build(s.state, step_);  // the first sensing's neighbour queries
  StartFailures();
  SenseThinkIntegrate();
  for (std::int32_t i : s.failing_now) {
    s.state.failed[static_cast<std::size_t>(i)] = kFailed;
    ++s.state.failed_count;
  }
  s.radio.Broadcast(s.pool, s.state, step_);
  s.beacons.Publish(s.pool, step_);
  s.state.x.swap(s.state.next_x);
  s.state.y.swap(s.state.next_y);
  s.state.z.swap(s.state.next_z);
  ++step_;
  if (!s.recorded_position.empty()) RecordKinematics(true);
  // observe at the new positions: the grid, the pair sweep and the per-UAV
  // metrics, which leave the hints for the next step's sensing
  s.grid.Build(s.state, step_);
  s.grid.SweepPairs(s.pool, s.state, s.hints);
  s.observer.Observe(s.pool, s.state, s.grid, s.hints, step_, s.radio.sent_last_step());
  if (s.observer.completed() || s.observer.ended() || step_ >= world_.max_steps) finished_ = true;

  PhaseSeconds total;
  total.index = s.grid.build_seconds();
  for (const Stages::Block& b : s.blocks) {
    total.sense += b.sense;
    total.control += b.control;
    total.integrate += b.integrate;
  }
  total.radio = s.radio.seconds();
  for (int t = 0; t < s.grid.threads(); ++t) total.metrics += s.grid.sweep(t).seconds;
  total.metrics += s.observer.seconds();
  total.swarm = s.observer.swarm_seconds();
  phase_total_ = total;
}

void Simulation::StartFailures() {
  // UAVs failing at this step: their controllers still tick, but from now on
  // they neither fly nor talk; they come straight down and rest
  Stages& s = *stages_;
  SwarmState& st = s.state;
  s.failing_now.clear();
  auto start = [&](std::size_t i) {
    st.failed[i] = kFailing;
    s.failing_now.push_back(static_cast<std::int32_t>(i));
    // rest on the highest box top under the UAV, or the floor
    const double x = st.x[i], y = st.y[i], z = st.z[i];
    double rest = world_.def.arena.min.z;
    for (std::int32_t id : world_.obstacles->Near({x, y, z})) {
      const Box& b = world_.obstacles->boxes()[static_cast<std::size_t>(id)];
      if (x >= b.min.x && x <= b.max.x && y >= b.min.y && y <= b.max.y && b.max.z <= z) rest = std::max(rest, b.max.z);
    }
    st.landing_z[i] = std::min(z, rest + world_.def.uav.radius);
    s.observer.Fail(step_, i);
  };
  for (; s.next_failure < world_.failures.size() && world_.failures[s.next_failure].step <= step_; ++s.next_failure) {
    const auto i = static_cast<std::size_t>(world_.failures[s.next_failure].uav);
    if (!st.failed[i]) start(i);
  }
  // then those Fail() asked for, in the order asked
  for (std::int32_t uav : s.asked_to_fail) {
    const auto i = static_cast<std::size_t>(uav);
    if (!st.failed[i]) start(i);
  }
  s.asked_to_fail.clear();
}

void Simulation::SenseThinkIntegrate() {
  // block by block on each thread: sense, think (the radio's message due now
  // in, the controllers, the outgoing message out), integrate
  Stages& s = *stages_;
  SwarmState& st = s.state;
  const double t = time();
  const double dt = world_.def.sim.dt;
  const Radio::Slot due = s.radio.Due(step_);
  double* path_length = s.observer.path_length().data();
  s.pool.ForThreads(world_.count, ThreadPool::kMinPerThread, [&](std::int64_t begin, std::int64_t end, int thread) {
    Stages::Block& blk = s.blocks[static_cast<std::size_t>(thread)];
    Radio::Counters& radio = s.radio.counters(thread);
    core::ControllerInput* in = blk.inputs.data();
    core::ControllerOutput* out = blk.outputs.data();

    const std::size_t block = s.block;
    for (auto b = static_cast<std::size_t>(begin); b < static_cast<std::size_t>(end); b += block) {
      const std::size_t e = std::min(static_cast<std::size_t>(end), b + block);
      const auto t0 = Clock::now();
      s.sensing.Block(st, s.grid, s.hints, step_, b, e, in, thread);
      // think: deliver the message due now (at most one), then tick the controllers
      const auto t1 = Clock::now();
      for (std::size_t i = b; i < e; ++i) {
        core::ControllerInput& input = in[i - b];
        input.time_s = static_cast<core::Real>(t);
        input.position = core::ToCore(core::Vec3d{st.x[i], st.y[i], st.z[i]});
        s.radio.Deliver(due, i, input, radio);
        if (s.beacons.enabled()) {
          core::Beacon* heard = blk.heard.data() + (i - b) * static_cast<std::size_t>(s.beacons.capacity());
          input.beacons = heard;
          input.beacon_count = s.beacons.Heard(st, s.grid, step_, i, heard, thread);
        }
      }
      controller_->Step(world_, static_cast<std::int32_t>(b), static_cast<std::int32_t>(e), in, out);
      for (std::size_t i = b; i < e; ++i) {
        core::ControllerOutput& o = out[i - b];
        if (st.failed[i]) {
          // a failed UAV: no control, no radio; it comes straight down
          o = core::ControllerOutput{};
          o.target = core::ToCore(core::Vec3d{st.x[i], st.y[i], st.landing_z[i]});
          o.speed_mps = static_cast<core::Real>(world_.def.uav.speed);
          o.mode = Mode::kFailed;
          o.dissolved = true;
        }
        st.mode[i] = o.mode;
        st.flags[i] = static_cast<std::uint8_t>((o.in_narrow ? kFlagNarrow : 0) | (o.goal_reached ? kFlagGoal : 0) |
                                                (o.dissolved ? kFlagDissolved : 0) | (o.repaired ? kFlagRepaired : 0) |
                                                (o.goal_unreachable ? kFlagUnreachable : 0));
        if (o.leader != st.leader[i]) {
          // a repair: the slot relative to the new leader (World::SlotOffset)
          st.leader[i] = o.leader;
          const core::FormationLink link = world_.Link(static_cast<std::int32_t>(i));
          st.slot_side[i] = link.leader == o.leader ? static_cast<std::uint8_t>(link.side) : kSlotFromPlan;
        }
        s.radio.Post(i, o, radio);
        if (!st.failed[i]) s.beacons.Send(step_, i, {st.x[i], st.y[i], st.z[i]}, core::ToWorld(o.target), thread);
      }
      // integrate into the next positions (this step's stay visible to the radio)
      const auto t2 = Clock::now();
      for (std::size_t i = b; i < e; ++i) {
        const core::ControllerOutput& o = out[i - b];
        const double ex = o.target.x - st.x[i];
        const double ey = o.target.y - st.y[i];
        const double ez = o.target.z - st.z[i];
        const double dist = std::sqrt(ex * ex + ey * ey + ez * ez);
        const double reach = o.speed_mps * dt;
        double moved;
        // (within a micrometre of a step: targets are the controllers' floats, a step from one to the next
        // is not a whole number of reaches in double)
        if (dist <= reach + 1e-6) {
          st.next_x[i] = o.target.x;
          st.next_y[i] = o.target.y;
          st.next_z[i] = o.target.z;
          moved = dist;
        } else {
          const double f = reach / dist;
          st.next_x[i] = st.x[i] + ex * f;
          st.next_y[i] = st.y[i] + ey * f;
          st.next_z[i] = st.z[i] + ez * f;
          moved = reach;
        }
        path_length[i] += moved;
        st.following[i] = (o.leader >= 0 && !o.dissolved) ? 1 : 0;
      }
      const auto t3 = Clock::now();
      blk.sense += Seconds(t0, t1);
      blk.control += Seconds(t1, t2);
      blk.integrate += Seconds(t2, t3);
    }
  });
}

Metrics Simulation::metrics() const {
  const Stages& s = *stages_;
  Metrics m;
  m.uav_count = world_.count;
  m.steps = step_;
  m.sim_time_s = time();
  s.observer.Fill(s.state, m);
  // leader-to-follower messages and beacons (docs/algorithm.md §12)
  m.messages_sent = s.radio.sent() + s.beacons.sent();
  m.messages_delivered = s.radio.delivered() + s.beacons.delivered();
  m.message_bytes = s.radio.sent() * static_cast<std::int64_t>(core::kMessageBytes) +
                    s.beacons.sent() * static_cast<std::int64_t>(core::kBeaconBytes);
  m.nan_readings = controller_->FaultCount();
  m.uav_failures = s.state.failed_count;
  m.readings_dropped = s.sensing.readings_dropped();
  return m;
}

}  // namespace triflock::sim
