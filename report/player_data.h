// The in-page player's data (report/player.js): one scenario's variants, positions kept every S steps and
// quantised to int16, written as a script file beside the page that pushes itself onto
// window.polywall.data, so the page works from file:// with nothing fetched.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "report/html_assets.h"
#include "scenario/scenario.h"
#include "sim/run.h"

namespace polywall::report {

// Each player's data file stays under this many bytes: S grows until it does.
inline constexpr std::size_t kPlayerBudgetBytes = 8'000'000;

struct PlayerInput {
  std::string name;     // the key of window.polywall.players
  std::string element;  // the id of the player's <div>
  const Scenario* scenario = nullptr;
  std::vector<std::pair<std::string, const RunResult*>> variants;  // label, run: left to right
  std::size_t budget = kPlayerBudgetBytes;
};

// The per-robot quantities a run holds besides its positions, as the player's colour modes: "pressure"
// (MPS), "correction" (the safety filter's |u - u_nom|) and "deadlock" (the liveness stage's 1 where a
// robot is in an escape, on a scale of 0 to 1). A mode is offered when any variant holds it; a variant
// without it is drawn in the plain colour, with a note in its panel.
std::vector<std::pair<std::string, const Eigen::MatrixXd*>> colour_fields(const RunResult& run);

// S: the smallest multiple of `save_every` for which `steps` steps of data, `bytes_per_frame` a kept
// frame plus `fixed` bytes, stay under `budget`; `steps` itself (two frames) when none does.
int player_stride(int steps, int save_every, std::size_t bytes_per_frame, std::size_t fixed,
                  std::size_t budget);

struct PlayerData {
  std::string js;      // the data file's text
  int every = 1;       // S
  double quantum = 0;  // world units per int16 unit
  int frames = 0;      // kept frames
};

// The data file of `in`. Throws InputError when a variant holds no trajectory.
PlayerData player_data(const PlayerInput& in);

// Where the page showing a player sits: DIR/index.html, or a page of its own under DIR/assets/.
enum class PageAt { top, assets };

// Writes DIR/assets/<stem>-player.js (or inlines it with --self-contained) and returns the player's HTML:
// its element, the data's <script> and a line giving S, the quantum and the size against the budget.
std::string add_player(AssetStore& store, const std::string& stem, const PlayerInput& in,
                       PageAt page = PageAt::top);

// The <script> loading player.js, once per page, after every player's data: DIR/assets/player.js, or
// inlined with --self-contained. "" when `needed` is false.
std::string player_script(AssetStore& store, bool needed, PageAt page = PageAt::top);

// player.js's source, built into the binary (report/CMakeLists.txt).
extern const char* const kPlayerJs;

}  // namespace polywall::report
