// The navigation field in the run store (sim/navigation_field.h): solved once per scenario, kept beside
// its runs, so that a report, a render or a run again of the same scenario does not solve it twice.
//
//   DIR/field.npy   float64 (ny, nx, 6), C order: per grid node phi, the direction (x, y), the weight w,
//                   wall (0/1) and held (0/1)
//   DIR/field.json  the scenario's hash, the grid (x0, y0, h, nx, ny), the unknowns and the solve's time
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "sim/navigation_field.h"

namespace polywall::store {

// The field stored in DIR for this very scenario (same hash); null when there is none, or it belongs to
// another scenario. A damaged file is an InputError that names it.
std::shared_ptr<const NavigationField> find_field(const std::string& dir, const Scenario& scenario);

// Writes DIR/field.npy and DIR/field.json, each atomically. RuntimeError when a write fails.
void write_field(const std::string& dir, const Scenario& scenario, const NavigationField& field);

// The scenario's field: the stored one, or a fresh solve, written to DIR when `write` is set. Null when
// the scenario steers straight, or has no obstacles.
std::shared_ptr<const NavigationField> obtain_field(const std::string& dir, const Scenario& scenario,
                                                    bool write);

// Each contender's field (null for one that steers straight), in order: a contender whose control is the
// scenario's keeps it in DIR, as a scenario without contenders does; another in DIR/<contender>/. One
// solve serves every contender with the same guidance.
std::vector<std::shared_ptr<const NavigationField>> contender_fields(const std::string& dir,
                                                                     const Scenario& scenario,
                                                                     const std::vector<Contender>& contenders,
                                                                     bool write);

}  // namespace polywall::store
