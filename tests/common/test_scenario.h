// Scenarios for tests, made the way a user makes them: JSON text through the real parser, so a test never
// holds a state a scenario file could not.
#pragma once

#include <string>

#include "scenario/scenario.h"

namespace polywall::testing {

// `json_text` merged (JSON merge patch, RFC 7386) onto the paper's scenario (scenarios/paper-diamond.json
// without its name, obstacles, tracked robots, snapshots and ORCA), then parsed by parse_scenario, which
// fills in its own defaults and checks everything as it does for a file. So a test writes only what it
// changes: `{"steps": 10, "swarm": {"rows": 3, "cols": 3}}`; a null removes a key:
// `{"methods": {"potential": null}}` leaves polygon_wall alone. Messages name the file "test.json", and
// without a "name" the scenario is called "test". Throws ScenarioError, like the parser.
Scenario test_scenario(const std::string& json_text);

}  // namespace polywall::testing
