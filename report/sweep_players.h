// Players for a sweep's runs that kept their trajectory (`polywall sweep --keep-trajectories`): a page each
// under DIR/assets/, linked from the run's heat-map cell. A page per run, not one page for all, so a reader
// loads only the run they open (a sweep keeps hundreds).
#pragma once

#include <map>
#include <string>

#include "report/html_assets.h"
#include "report/phase_times.h"
#include "report/sweep_data.h"

namespace polywall::report {

// Each kept run's player page stays under this many bytes of data: S grows until it does.
inline constexpr std::size_t kSweepPlayerBudgetBytes = 2'000'000;

// The folder of a run holding its trajectory.npy, SWEEP/runs/<first two hex digits>/<id>/; "" when the run
// kept no trajectory.
std::string kept_run_dir(const std::string& sweep_dir, const std::string& run_id);

// Writes a player page for every run of `sweep` that kept its trajectory, and returns each one's href
// from index.html by run id. A run whose files can't be read gets no page (its error goes to `notes`).
std::map<std::string, std::string> add_run_players(const SweepData& sweep, AssetStore& store,
                                                   const std::string& stem, PhaseTimes& times,
                                                   std::string& notes);

}  // namespace polywall::report
