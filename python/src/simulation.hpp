// triflock.Simulation (docs/python.md): a flight stepped from Python, with the
// simulator's state as read-only numpy arrays over its own memory.
#pragma once

#include <pybind11/pybind11.h>

namespace triflock::python {

void BindSimulation(pybind11::module_& m);

}  // namespace triflock::python
