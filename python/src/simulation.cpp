#include "simulation.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <Python.h>

#include <chrono>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>

#include "callback_swarm.hpp"
#include "recording_swarm.hpp"
#include "scenario_source.hpp"
#include "sensor_record.hpp"
#include "triflock/io/run_output.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace triflock::python {

namespace py = pybind11;

namespace {

using Clock = std::chrono::steady_clock;

// steps flown between two looks for a pending KeyboardInterrupt
constexpr std::int64_t kStepsBetweenSignalChecks = 256;

// A flight and everything it points into. Never moved once made (pybind11 keeps
// it where it was constructed): the simulation holds a reference to `world`.
class PySimulation {
 public:
  PySimulation(const ScenarioSource& scenario, int threads, std::optional<std::uint64_t> seed, py::object controller)
      : def_(scenario.WithSeed(seed)), world_(sim::BuildWorld(def_)) {
    if (threads < 0) throw py::value_error("threads must be >= 0 (0: every core)");
    std::unique_ptr<sim::SwarmController> swarm;
    if (controller.is_none()) {
      swarm = std::make_unique<RecordingSwarm>(sim::MakeSwarmController(world_), &sensors_);
    } else {
      if (!PyCallable_Check(controller.ptr())) throw py::type_error("controller must be a function: fn(obs) -> targets");
      auto callback = std::make_unique<CallbackSwarm>(std::move(controller), &sensors_);
      callback_ = callback.get();
      swarm = std::move(callback);
    }
    sim_ = std::make_unique<sim::Simulation>(world_, threads, std::move(swarm));
    sim_->set_kinematics_record(true);
  }

  std::int64_t Step(std::int64_t n) {
    if (n < 0) throw py::value_error("step(n): n must be >= 0");
    // a controller function that steps its own simulation would re-enter the middle of a step
    if (stepping_) throw std::runtime_error("step() called during a step (from the controller function?)");
    stepping_ = true;
    struct Unmark {
      bool* flag;
      ~Unmark() { *flag = false; }
    } unmark{&stepping_};
    std::int64_t flown = 0;
    const auto t0 = Clock::now();
    struct AddWall {  // also when an error leaves
      PySimulation* self;
      Clock::time_point t0;
      ~AddWall() { self->wall_s_ += std::chrono::duration<double>(Clock::now() - t0).count(); }
    } add_wall{this, t0};
    if (callback_) {
      // the controller is Python: the GIL stays held, one step at a time
      while (flown < n && !sim_->Finished()) {
        callback_->set_time(sim_->time());
        sim_->Step();
        ++flown;
        if (std::exception_ptr error = callback_->take_error()) std::rethrow_exception(error);
      }
      return flown;
    }
    while (flown < n && !sim_->Finished()) {
      {
        py::gil_scoped_release release;
        const std::int64_t until = std::min(n, flown + kStepsBetweenSignalChecks);
        for (; flown < until && !sim_->Finished(); ++flown) sim_->Step();
      }
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
    }
    return flown;
  }

  void SetGoal(std::int32_t uav, const std::vector<double>& xyz) {
    if (xyz.size() != 3) throw py::value_error("set_goal: the goal is [x, y, z]");
    const sim::Vec3 goal{xyz[0], xyz[1], xyz[2]};
    const sim::ArenaDef& arena = def_.arena;
    for (int a = 0; a < 3; ++a) {
      if (!(goal[a] >= arena.min[a] && goal[a] <= arena.max[a])) {
        throw py::value_error("set_goal: the goal lies outside the arena");
      }
    }
    sim::SetGoal(world_, uav, goal);
  }

  py::dict Metrics() const {
    const auto json = io::MetricsJson(sim_->metrics(), wall_s_, false);
    return py::module_::import("json").attr("loads")(json.dump());
  }

  const sim::WorldDef& def() const { return def_; }
  const sim::World& world() const { return world_; }
  const sim::Simulation& simulation() const { return *sim_; }
  sim::Simulation& simulation() { return *sim_; }
  const SensorRecord& sensors() const { return sensors_; }
  double wall_s() const { return wall_s_; }

 private:
  sim::WorldDef def_;
  sim::World world_;
  SensorRecord sensors_;
  CallbackSwarm* callback_ = nullptr;  // owned by sim_
  bool stepping_ = false;
  std::unique_ptr<sim::Simulation> sim_;
  double wall_s_ = 0.0;
};

// A read-only numpy view of `data` (rows x columns, C order; columns 0: one
// dimension) that keeps `owner`, the Python Simulation, alive as its base.
template <class T>
py::array View(const T* data, std::int32_t rows, std::int32_t columns, const py::object& owner) {
  py::array a = columns > 0
                    ? py::array_t<T>({static_cast<py::ssize_t>(rows), static_cast<py::ssize_t>(columns)},
                                     {static_cast<py::ssize_t>(sizeof(T)) * columns, static_cast<py::ssize_t>(sizeof(T))},
                                     data, owner)
                    : py::array_t<T>({static_cast<py::ssize_t>(rows)}, {static_cast<py::ssize_t>(sizeof(T))}, data, owner);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

}  // namespace

void BindSimulation(py::module_& m) {
  py::class_<PySimulation>(m, "Simulation", R"doc(
A flight of a scenario, stepped from Python (docs/python.md).

Simulation(scenario, threads=1, seed=None, controller=None)

threads: worker threads (0: every core); the flight is the same for any count.
seed: replaces the scenario's seed (as the command line's --seed).
controller: None flies the paper's controller on every UAV; a function fn(obs)
  flies instead (slow: one Python call a step; docs/python.md).

positions, velocities, sensors, modes and leaders are read-only numpy arrays over
the simulator's own memory: no copy is made, and an array taken once stays
current after every step while the Simulation lives (the array keeps it alive).
)doc")
      .def(py::init<const ScenarioSource&, int, std::optional<std::uint64_t>, py::object>(), py::arg("scenario"),
           py::arg("threads") = 1, py::arg("seed") = py::none(), py::arg("controller") = py::none())
      .def("step", &PySimulation::Step, py::arg("n") = 1,
           "Flies n steps (fewer once done); returns how many were flown.")
      .def_property_readonly("time", [](const PySimulation& s) { return s.simulation().time(); }, "s, simulated")
      .def_property_readonly("steps", [](const PySimulation& s) { return s.simulation().step(); }, "steps flown")
      .def_property_readonly("dt", [](const PySimulation& s) { return s.def().sim.dt; }, "s, one step")
      .def_property_readonly("done", [](const PySimulation& s) { return s.simulation().Finished(); },
                             "every UAV reached its goal (or can do nothing more), or sim.max_time is up")
      .def_property_readonly("success", [](const PySimulation& s) { return s.simulation().MissionAccomplished(); },
                             "the mission is accomplished (so far)")
      .def_property_readonly("count", [](const PySimulation& s) { return s.world().count; }, "UAVs")
      .def_property_readonly("threads", [](const PySimulation& s) { return s.simulation().threads(); })
      .def_property_readonly(
          "positions",
          [](py::object self) {
            const auto& s = self.cast<const PySimulation&>();
            return View(s.simulation().recorded_positions(), s.world().count, 3, self);
          },
          "count x 3, m: x, y, z of every UAV (a read-only view, current after every step)")
      .def_property_readonly(
          "velocities",
          [](py::object self) {
            const auto& s = self.cast<const PySimulation&>();
            return View(s.simulation().recorded_velocities(), s.world().count, 3, self);
          },
          "count x 3, m/s: each UAV's velocity over the last step (0 before the first)")
      .def_property_readonly(
          "sensors",
          [](py::object self) {
            const auto& s = self.cast<const PySimulation&>();
            return View(s.sensors().data(), s.world().count, core::kDirCount, self);
          },
          "count x 6, m: the readings of the last step, front, back, left, right, top, bottom (+inf: nothing)")
      .def_property_readonly(
          "modes",
          [](py::object self) {
            const auto& s = self.cast<const PySimulation&>();
            static_assert(sizeof(core::Mode) == 1, "a mode is one byte");
            return View(reinterpret_cast<const std::uint8_t*>(s.simulation().modes().data()), s.world().count, 0,
                        self);
          },
          "count, uint8: each UAV's mode, an index into triflock.MODES")
      .def_property_readonly(
          "mode_names",
          [](const PySimulation& s) {
            std::vector<std::string> names;
            for (core::Mode mode : s.simulation().modes()) names.emplace_back(core::ModeName(mode));
            return names;
          },
          "each UAV's mode by name (a new list)")
      .def_property_readonly(
          "leaders",
          [](py::object self) {
            const auto& s = self.cast<const PySimulation&>();
            return View(s.simulation().leaders().data(), s.world().count, 0, self);
          },
          "count, int32: the UAV each one follows now (-1: it leads its team)")
      .def_property_readonly(
          "following",
          [](py::object self) {
            const auto& s = self.cast<const PySimulation&>();
            return View(s.simulation().following().data(), s.world().count, 0, self);
          },
          "count, uint8: 1 while the UAV flies in formation")
      .def("metrics", &PySimulation::Metrics, "The flight's figures so far: the dict metrics.json holds.")
      .def(
          "fail", [](PySimulation& s, std::int32_t uav) { s.simulation().Fail(uav); }, py::arg("uav"),
          "Fails a UAV at the next step, as faults.uav_failures does: it comes down and stays.")
      .def("set_goal", &PySimulation::SetGoal, py::arg("uav"), py::arg("xyz"),
           "Changes a UAV's goal: the team goal for the team leader, else its individual goal "
           "(flown to once the formation dissolves).")
      .def_property_readonly(
          "goals",
          [](const PySimulation& s) {
            py::array_t<double> out({s.world().count, 3});
            CallbackSwarm::GoalsOf(s.world(), out.mutable_data());
            return out;
          },
          "count x 3, m: each UAV's goal (its individual goal, else the team goal plus its formation slot); a copy")
      .def("__repr__", [](const PySimulation& s) {
        return "<triflock.Simulation " + s.def().name + ": " + std::to_string(s.world().count) + " UAVs, t = " +
               std::to_string(s.simulation().time()) + " s" + (s.simulation().Finished() ? ", done>" : ">");
      });
}

}  // namespace triflock::python
