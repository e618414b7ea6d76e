// The extension module flexarm._flexarm: each subject binds itself; the optional ones only when their library was
// built (python/CMakeLists.txt sets their macros), and `features` tells which are there.
#include "bindings.hpp"

namespace {

struct OptionalPart {
  const char* name;
  void (*bind)(pybind11::module_&);
};

const OptionalPart kBuiltParts[] = {
#ifdef FLEXARM_PYTHON_SIMULATION
    {"simulation", flexarm::python::bind_simulation},
#endif
#ifdef FLEXARM_PYTHON_OPTIMIZATION
    {"optimization", flexarm::python::bind_optimization},
#endif
#ifdef FLEXARM_PYTHON_IDENTIFICATION
    {"identification", flexarm::python::bind_identification},
#endif
#ifdef FLEXARM_PYTHON_PARAMETERS
    {"parameters", flexarm::python::bind_parameters},
#endif
    {nullptr, nullptr},
};

}  // namespace

PYBIND11_MODULE(_flexarm, module) {
  using namespace flexarm::python;
  module.doc() = "flexarm: rest-to-rest planning for a one-link flexible arm (De Luca & Di Giovanni 2001), in C++.";
  module.attr("__version__") = FLEXARM_VERSION;
  bind_errors(module);
  bind_model(module);
  bind_plan(module);
  bind_shaping(module);
  bind_two_link(module);
  py::dict features;
  for (const char* name : {"simulation", "optimization", "identification", "parameters"}) features[name] = false;
  for (const OptionalPart& part : kBuiltParts) {
    if (!part.name) break;
    part.bind(module);
    features[part.name] = true;
  }
  module.attr("features") = features;
}
