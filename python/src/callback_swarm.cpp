#include "callback_swarm.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace triflock::python {

namespace py = pybind11;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// a read-only count x columns array of `T` (numpy owns it)
template <class T>
py::array_t<T> NewArray(std::int32_t count, std::int32_t columns) {
  py::array_t<T> a = columns > 0 ? py::array_t<T>({count, columns}) : py::array_t<T>(count);
  return a;
}

void Freeze(const py::array& a) { a.attr("setflags")(py::arg("write") = false); }

// `obj` as a double array of `count` entries (a number: the same for every UAV)
py::array_t<double> PerUav(const py::handle& obj, std::int32_t count, const char* what) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(obj);
  if (!a) throw py::value_error(fmt::format("controller: {} must be a number or one a UAV", what));
  if (a.ndim() == 0) {
    py::array_t<double> full(count);
    std::fill(full.mutable_data(), full.mutable_data() + count, *a.data());
    return full;
  }
  if (a.ndim() != 1 || a.shape(0) != count) {
    throw py::value_error(fmt::format("controller: {} must be a number or one a UAV ({}), not shape {}", what, count,
                                      std::string(py::str(a.attr("shape")))));
  }
  return a;
}

}  // namespace

CallbackSwarm::~CallbackSwarm() = default;

void CallbackSwarm::Init(const sim::World& world) {
  count_ = world.count;
  record_->Resize(count_);
  position_ = NewArray<double>(count_, 3);
  inbox_ = NewArray<double>(count_, 3);
  goal_ = NewArray<double>(count_, 3);
  inbox_sender_ = NewArray<std::int32_t>(count_, 0);
  leader_ = NewArray<std::int32_t>(count_, 0);
  sensors_ = NewArray<double>(count_, core::kDirCount);
  std::int32_t* leader = leader_.mutable_data();
  for (std::int32_t i = 0; i < count_; ++i) leader[i] = world.Link(i).leader;
  sequence_.assign(static_cast<std::size_t>(count_), 0);
  obs_ = py::dict();
  obs_["time"] = 0.0;
  obs_["position"] = position_;
  obs_["sensors"] = sensors_;
  obs_["inbox"] = inbox_;
  obs_["inbox_sender"] = inbox_sender_;
  obs_["goal"] = goal_;
  obs_["leader"] = leader_;
  for (const py::array& a : {py::array(position_), py::array(sensors_), py::array(inbox_), py::array(inbox_sender_),
                             py::array(goal_), py::array(leader_)}) {
    Freeze(a);
  }
}

void CallbackSwarm::GoalsOf(const sim::World& world, double* out) {
  for (std::int32_t i = 0; i < world.count; ++i) {
    sim::Vec3 g;
    const auto k = static_cast<std::size_t>(i);
    if (!world.has_individual.empty() && world.has_individual[k]) {
      const auto it = std::lower_bound(world.individual.begin(), world.individual.end(), i,
                                       [](const sim::IndividualGoal& e, std::int32_t id) { return e.uav < id; });
      g = it->goal;
    } else {
      const auto team = static_cast<std::size_t>(world.team_of[k]);
      g = world.waypoints[static_cast<std::size_t>(world.team_waypoint_start[team + 1] - 1)] + world.Slot(i);
    }
    out[3 * k] = g.x;
    out[3 * k + 1] = g.y;
    out[3 * k + 2] = g.z;
  }
}

void CallbackSwarm::Hover(const sim::World& world, std::int32_t begin, std::int32_t end,
                          const core::ControllerInput* inputs, core::ControllerOutput* outputs) const {
  const std::int32_t* leader = leader_.data();
  for (std::int32_t i = begin; i < end; ++i) {
    core::ControllerOutput& o = outputs[i - begin];
    o = core::ControllerOutput{};
    o.target = inputs[i - begin].position;
    o.speed_mps = static_cast<core::Real>(world.def.uav.speed);
    o.mode = core::Mode::kWait;
    o.leader = leader[i];
  }
}

void CallbackSwarm::Step(const sim::World& world, std::int32_t begin, std::int32_t end,
                         const core::ControllerInput* inputs, core::ControllerOutput* outputs) {
  // (WholeSwarm: begin 0, end count, on the thread that called Simulation::Step, which holds the GIL)
  record_->Write(begin, end, inputs);
  Hover(world, begin, end, inputs, outputs);  // unless fn says otherwise
  try {
    // obs, in place (the arrays are read-only to Python, not to us)
    auto* position = static_cast<double*>(position_.request().ptr);
    auto* sensors = static_cast<double*>(sensors_.request().ptr);
    auto* inbox = static_cast<double*>(inbox_.request().ptr);
    auto* sender = static_cast<std::int32_t*>(inbox_sender_.request().ptr);
    const double* readings = record_->data();
    for (std::int32_t i = begin; i < end; ++i) {
      const core::ControllerInput& in = inputs[i - begin];
      const auto k = static_cast<std::size_t>(i);
      for (int a = 0; a < 3; ++a) position[3 * k + static_cast<std::size_t>(a)] = in.position[a];
      for (int d = 0; d < core::kDirCount; ++d) {
        const double r = readings[core::kDirCount * k + static_cast<std::size_t>(d)];
        sensors[core::kDirCount * k + static_cast<std::size_t>(d)] = r;
        if (std::isnan(r)) ++nan_readings_;
      }
      if (in.inbox_count > 0) {
        const core::Message& m = in.inbox[in.inbox_count - 1];
        for (int a = 0; a < 3; ++a) inbox[3 * k + static_cast<std::size_t>(a)] = m.position[a];
        sender[k] = static_cast<std::int32_t>(m.sender);
      } else {
        for (int a = 0; a < 3; ++a) inbox[3 * k + static_cast<std::size_t>(a)] = kNaN;
        sender[k] = -1;
      }
    }
    GoalsOf(world, static_cast<double*>(goal_.request().ptr));
    obs_["time"] = time_s_;
    const py::object result = fn_(obs_);
    Take(world, result, inputs, outputs);
  } catch (...) {
    // the UAVs hover this step; the error is raised once the step is over
    error_ = std::current_exception();
    Hover(world, begin, end, inputs, outputs);
  }
}

void CallbackSwarm::Take(const sim::World& world, const py::handle& result, const core::ControllerInput* inputs,
                         core::ControllerOutput* outputs) {
  py::object target_obj = py::reinterpret_borrow<py::object>(result);
  py::object speed_obj, send_obj, mode_obj;
  if (py::isinstance<py::dict>(result)) {
    const py::dict d = py::reinterpret_borrow<py::dict>(result);
    if (!d.contains("target")) throw py::value_error("controller: the dict it returns needs \"target\" (count x 3)");
    for (const auto& item : d) {
      const std::string key = py::str(item.first);
      if (key == "target") {
        target_obj = py::reinterpret_borrow<py::object>(item.second);
      } else if (key == "speed") {
        speed_obj = py::reinterpret_borrow<py::object>(item.second);
      } else if (key == "send") {
        send_obj = py::reinterpret_borrow<py::object>(item.second);
      } else if (key == "mode") {
        mode_obj = py::reinterpret_borrow<py::object>(item.second);
      } else {
        throw py::value_error(fmt::format("controller: unknown key \"{}\" (target, speed, send, mode)", key));
      }
    }
  }
  const auto target = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(target_obj);
  if (!target || target.ndim() != 2 || target.shape(0) != count_ || target.shape(1) != 3) {
    const std::string shape = target ? std::string(py::str(target.attr("shape"))) : "not an array";
    throw py::value_error(
        fmt::format("controller: the target must be a {} x 3 array of coordinates (m), not {}", count_, shape));
  }
  const double max_speed = world.def.uav.speed * std::max(1.0, world.def.uav.boost);
  py::array_t<double> speed, send, mode;
  if (speed_obj) speed = PerUav(speed_obj, count_, "speed");
  if (send_obj) send = PerUav(send_obj, count_, "send");
  if (mode_obj) mode = PerUav(mode_obj, count_, "mode");
  const double* t = target.data();
  const double accuracy = world.def.planner.accuracy;
  const double* goal = goal_.data();
  for (std::int32_t i = 0; i < count_; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const double x = t[3 * k], y = t[3 * k + 1], z = t[3 * k + 2];
    if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
      throw py::value_error(fmt::format("controller: UAV {}'s target is not finite ({}, {}, {})", i, x, y, z));
    }
    core::ControllerOutput& o = outputs[i];
    o.target = core::ToCore(core::Vec3d{x, y, z});
    if (speed_obj) {
      const double v = speed.data()[k];
      if (!(v >= 0.0)) throw py::value_error(fmt::format("controller: UAV {}'s speed {} is not >= 0", i, v));
      o.speed_mps = static_cast<core::Real>(std::min(v, max_speed));
    }
    // its goal: reached within planner.accuracy, as the paper's controller counts it
    const core::Vec3 p = inputs[i].position;
    const double dx = p.x - goal[3 * k], dy = p.y - goal[3 * k + 1], dz = p.z - goal[3 * k + 2];
    const bool reached = std::sqrt(dx * dx + dy * dy + dz * dz) <= accuracy;
    o.goal_reached = reached;
    o.dissolved = reached;
    o.mode = reached ? core::Mode::kDone : core::Mode::kCruise;
    if (mode_obj) {
      const double m = mode.data()[k];
      if (!(m >= 0.0 && m < static_cast<double>(core::kModeCount - 1)) || m != std::floor(m)) {
        throw py::value_error(fmt::format("controller: UAV {}'s mode {} is not one of 0 .. {} (triflock.MODES)", i, m,
                                          core::kModeCount - 2));
      }
      o.mode = static_cast<core::Mode>(static_cast<int>(m));
    }
    if (send_obj && send.data()[k] != 0.0) {
      o.send = true;
      o.message.kind = core::MessageKind::kPosition;
      o.message.flags = static_cast<std::uint8_t>(o.leader < 0 ? core::kFlagRoot : 0);
      o.message.sender = static_cast<std::uint32_t>(i);
      o.message.sequence = sequence_[k]++;
      o.message.position[0] = o.target.x;
      o.message.position[1] = o.target.y;
      o.message.position[2] = o.target.z;
    }
  }
}

}  // namespace triflock::python
