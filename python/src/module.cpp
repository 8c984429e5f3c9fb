// The Python module triflock's compiled part, triflock._triflock (docs/python.md):
// scenarios (the command line's loader, overrides and errors), run folders,
// random worlds and sweeps; Simulation is in simulation.cpp. The package's
// pure-Python part (python/triflock/) wraps it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <Python.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scenario_source.hpp"
#include "simulation.hpp"
#include "triflock/core/controller.hpp"
#include "triflock/io/output_error.hpp"
#include "triflock/io/run_output.hpp"
#include "triflock/io/sweep.hpp"
#include "triflock/scenario/scenario.hpp"
#include "triflock/scenario/worlds.hpp"
#include "triflock/sim/simulation.hpp"
#include "triflock/sim/world.hpp"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace triflock::python {

namespace {

using Clock = std::chrono::steady_clock;

// a text has no file name of its own: errors name it so, and its scenario is
// called kTextScenarioName unless it says `name:`
constexpr const char* kTextFileName = "<string>";
constexpr const char* kTextScenarioName = "scenario";

constexpr std::int64_t kStepsBetweenSignalChecks = 256;

sim::WorldDef Load(bool is_file, const std::string& path_or_text, const std::vector<std::string>& overrides,
                   std::optional<std::uint64_t> seed) {
  scenario::LoadOptions options;
  options.overrides = overrides;
  options.seed = seed;
  if (is_file) return scenario::LoadScenarioFile(path_or_text, options);
  sim::WorldDef def = scenario::LoadScenarioText(path_or_text, kTextFileName, options);
  if (def.name == fs::path(kTextFileName).stem().string()) def.name = kTextScenarioName;
  return def;
}

// `triflock run`'s flight and run folder, on the paper's controller
py::dict Run(const ScenarioSource& source, const fs::path& out_dir, int threads, std::optional<std::uint64_t> seed) {
  if (threads < 0) throw py::value_error("threads must be >= 0 (0: every core)");
  const sim::WorldDef def = source.WithSeed(seed);
  const sim::World world = sim::BuildWorld(def);
  const fs::path dir = out_dir.empty() ? fs::path("runs") / def.name : out_dir;
  io::PrepareRunFolder(dir);
  const auto start = Clock::now();
  sim::Simulation sim(world, threads, sim::MakeSwarmController(world));
  io::RunRecorder recorder(dir, scenario::ResolvedYaml(def), def.output);
  bool interrupted = false;
  double wall = 0.0;
  {
    py::gil_scoped_release release;
    recorder.Record(sim);
    while (!sim.Finished()) {
      for (std::int64_t k = 0; k < kStepsBetweenSignalChecks && !sim.Finished(); ++k) {
        sim.Step();
        recorder.Record(sim);
      }
      py::gil_scoped_acquire acquire;
      if (PyErr_CheckSignals() != 0) {
        interrupted = true;  // what was flown is written, as the command line does on SIGINT
        break;
      }
    }
    wall = std::chrono::duration<double>(Clock::now() - start).count();
    recorder.Finish(sim, wall, interrupted);
  }
  if (interrupted) throw py::error_already_set();
  const auto json = io::MetricsJson(sim.metrics(), wall, false);
  py::dict metrics = py::module_::import("json").attr("loads")(json.dump());
  metrics["run_dir"] = dir.string();
  return metrics;
}

py::list Worlds(int count, std::uint64_t seed, const std::optional<std::vector<int>>& uavs,
                const std::optional<std::vector<std::string>>& kinds, const std::optional<fs::path>& out_dir,
                bool text) {
  scenario::WorldsOptions options;
  if (count < 0) throw py::value_error("worlds: count must be >= 0");
  options.count = count;
  options.seed = seed;
  if (uavs) {
    for (int n : *uavs) {
      if (n < 1 || n > 100000) throw py::value_error("worlds: a swarm size is 1 .. 100000");
    }
    options.uavs = *uavs;
  }
  if (kinds) {
    options.kinds.clear();
    for (const std::string& k : *kinds) options.kinds.push_back(scenario::ParseWorldKind(k));
  }
  std::vector<scenario::GeneratedWorld> worlds;
  {
    py::gil_scoped_release release;
    worlds = out_dir ? scenario::WriteWorlds(options, *out_dir) : scenario::GenerateWorlds(options);
  }
  py::list rows;
  for (const scenario::GeneratedWorld& w : worlds) {
    py::dict row;
    row["name"] = w.name;
    row["uavs"] = w.uavs;
    row["kind"] = std::string(scenario::WorldKindName(w.kind));
    row["optimum_m"] = w.optimum_m;
    row["draws"] = w.draws;
    if (out_dir) row["path"] = (*out_dir / (w.name + ".yaml")).string();
    if (text) row["text"] = w.text;
    rows.append(row);
  }
  return rows;
}

int Sweep(const std::vector<std::string>& paths, const std::optional<std::string>& seeds,
          const std::vector<std::string>& sets, int jobs, const std::string& keep, const fs::path& out_dir,
          const std::optional<fs::path>& binary) {
  io::SweepOptions options;
  options.paths = paths;
  if (seeds) options.seeds = io::ParseSeedRange(*seeds);
  options.sets = sets;
  if (jobs < 0) throw py::value_error("sweep: jobs must be >= 0 (0: every core)");
  options.jobs = jobs;
  options.keep = io::ParseSweepKeep(keep);
  options.out = out_dir;
  options.binary = binary ? *binary : fs::path(TRIFLOCK_BINARY);
  if (!fs::exists(options.binary)) {
    throw py::value_error("sweep: no triflock binary at " + options.binary.string() + " (give binary=...)");
  }
  py::gil_scoped_release release;
  return io::RunSweep(options);
}

}  // namespace

sim::WorldDef ScenarioSource::WithSeed(std::optional<std::uint64_t> other) const {
  if (!other || other == seed) return def;
  return Load(is_file, path_or_text, overrides, other);
}

ScenarioSource LoadSource(bool is_file, std::string path_or_text, std::vector<std::string> overrides,
                          std::optional<std::uint64_t> seed) {
  ScenarioSource s;
  s.def = Load(is_file, path_or_text, overrides, seed);
  s.is_file = is_file;
  s.path_or_text = std::move(path_or_text);
  s.file_name = is_file ? s.path_or_text : kTextFileName;
  s.overrides = std::move(overrides);
  s.seed = seed;
  return s;
}

}  // namespace triflock::python

PYBIND11_MODULE(_triflock, m) {
  using namespace triflock;
  using triflock::python::ScenarioSource;
  m.doc() = "triflock's compiled core (docs/python.md); use the package triflock";

  // ScenarioError: what the command line prints, with its parts as attributes
  static py::exception<scenario::ScenarioError> scenario_error(m, "ScenarioError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const scenario::ScenarioError& e) {
      py::object error = py::handle(scenario_error.ptr())(e.what());
      error.attr("file") = e.file;
      error.attr("line") = e.line;
      error.attr("column") = e.column;
      error.attr("key") = e.key;
      error.attr("message") = e.message;
      PyErr_SetObject(scenario_error.ptr(), error.ptr());
    } catch (const io::OutputError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });

  py::class_<ScenarioSource>(m, "Scenario", "A loaded, validated scenario (triflock.load).")
      .def_property_readonly("name", [](const ScenarioSource& s) { return s.def.name; })
      .def_property_readonly("seed", [](const ScenarioSource& s) { return s.def.seed; })
      .def_property_readonly("count", [](const ScenarioSource& s) { return s.def.swarm.count; }, "UAVs")
      .def_property_readonly("dt", [](const ScenarioSource& s) { return s.def.sim.dt; }, "s")
      .def_property_readonly("max_time", [](const ScenarioSource& s) { return s.def.sim.max_time; }, "s")
      .def_property_readonly("speed", [](const ScenarioSource& s) { return s.def.uav.speed; }, "m/s, uav.speed")
      .def_property_readonly("lattice_step", [](const ScenarioSource& s) { return s.def.planner.step; },
                             "m, planner.step")
      .def_property_readonly("accuracy", [](const ScenarioSource& s) { return s.def.planner.accuracy; },
                             "m, planner.accuracy: a goal is reached within it")
      .def_property_readonly("source", [](const ScenarioSource& s) { return s.file_name; },
                             "the file it was read from, or \"<string>\"")
      .def_property_readonly("overrides", [](const ScenarioSource& s) { return s.overrides; },
                             "the set= overrides, as key.path=value")
      .def_property_readonly(
          "arena",
          [](const ScenarioSource& s) {
            const auto& a = s.def.arena;
            return std::vector<std::vector<double>>{{a.min.x, a.min.y, a.min.z}, {a.max.x, a.max.y, a.max.z}};
          },
          "[[min x, y, z], [max x, y, z]], m")
      .def_property_readonly(
          "boxes",
          [](const ScenarioSource& s) {
            py::array_t<double> out({static_cast<py::ssize_t>(s.def.obstacles.size()), py::ssize_t{6}});
            double* p = out.mutable_data();
            for (const auto& b : s.def.obstacles) {
              for (double v : {b.min.x, b.min.y, b.min.z, b.max.x, b.max.y, b.max.z}) *p++ = v;
            }
            return out;
          },
          "M x 6, m: every obstacle as a box, min x, y, z then max x, y, z (a copy)")
      .def_property_readonly("yaml", [](const ScenarioSource& s) { return scenario::ResolvedYaml(s.def); },
                             "every value used, as scenario.resolved.yaml holds it")
      .def("__repr__", [](const ScenarioSource& s) {
        return "<triflock.Scenario " + s.def.name + ": " + std::to_string(s.def.swarm.count) + " UAVs, " +
               std::to_string(s.def.obstacles.size()) + " obstacle boxes, seed " + std::to_string(s.def.seed) + ">";
      });

  m.def("_load", &python::LoadSource, py::arg("is_file"), py::arg("path_or_text"), py::arg("overrides"),
        py::arg("seed") = py::none());
  m.def("_run", &python::Run, py::arg("scenario"), py::arg("out_dir"), py::arg("threads") = 0,
        py::arg("seed") = py::none());
  m.def("_worlds", &python::Worlds, py::arg("count"), py::arg("seed"), py::arg("uavs") = py::none(),
        py::arg("kinds") = py::none(), py::arg("out_dir") = py::none(), py::arg("text") = false);
  m.def("_sweep", &python::Sweep, py::arg("paths"), py::arg("seeds"), py::arg("sets"), py::arg("jobs"),
        py::arg("keep"), py::arg("out_dir"), py::arg("binary") = py::none());
  python::BindSimulation(m);

  py::tuple modes(core::kModeCount);
  for (int k = 0; k < core::kModeCount; ++k) modes[static_cast<std::size_t>(k)] = core::kModeNames[k];
  m.attr("MODES") = modes;
  py::tuple sensors(core::kDirCount);
  for (int k = 0; k < core::kDirCount; ++k) sensors[static_cast<std::size_t>(k)] = core::kDirNames[k];
  m.attr("SENSORS") = sensors;
  m.attr("BINARY") = TRIFLOCK_BINARY;
}
