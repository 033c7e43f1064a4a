// The `polywall` Python module: polywall's simulation core for notebooks and scripts.
#include <pybind11/pybind11.h>

#include "python/bindings.h"

PYBIND11_MODULE(polywall, m) {
  m.doc() =
      "polywall: the potential and polygon_wall obstacle-avoidance methods of Shibahara & Sawada, from "
      "Python.\n\n"
      "The same simulation core as the polywall command, with the same validation and messages:\n\n"
      "    sc = polywall.load_scenario('scenarios/paper-diamond.json')\n"
      "    r = polywall.simulate(sc, 'polygon_wall', save_every=10)\n"
      "    r.trajectory        # numpy (frames, N, 2)\n"
      "    r.metrics           # dict, the keys of metrics.json\n\n"
      "Bad input raises ScenarioError (a ValueError), a run that cannot go on SimulationError (a "
      "RuntimeError); their messages are the command line's.";
  m.attr("__version__") = POLYWALL_VERSION;
  polywall::python::add_errors(m);
  polywall::python::add_scenario(m);
  polywall::python::add_simulate(m);
  polywall::python::add_sweep(m);
}
