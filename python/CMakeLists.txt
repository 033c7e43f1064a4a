# The `polywall` Python module (pybind11), for Debian's /usr/bin/python3 and its python3-numpy.
set(Python_EXECUTABLE /usr/bin/python3)
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation, whose serial link costs more than it gains over a static sim/.
pybind11_add_module(polywall_python NO_EXTRAS
  module.cpp
  errors.cpp
  scenario_binding.cpp
  result.cpp
  simulate_binding.cpp
  controller.cpp
  sweep_binding.cpp
)
set_target_properties(polywall_python PROPERTIES OUTPUT_NAME polywall)
target_include_directories(polywall_python PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(polywall_python PRIVATE POLYWALL_VERSION="${PROJECT_VERSION}")
target_link_libraries(polywall_python PRIVATE polywall_sweep polywall_store polywall_sim nlohmann_json::nlohmann_json
                      fmt::fmt polywall_warnings)

# Where the module goes under an install prefix: Debian's layout, PREFIX/lib/python3/dist-packages, which
# /usr/bin/python3 searches when the prefix is /usr.
set(POLYWALL_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE INTERNAL "")
# A shared module links these static libraries, so they are compiled position-independent.
set_target_properties(polywall_sweep polywall_store polywall_render polywall_sim polywall_scenario PROPERTIES
                      POSITION_INDEPENDENT_CODE ON)
