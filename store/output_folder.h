// A command's hold on its output folder, and the status.json it leaves there last.
//
// Every command that writes into a folder claims it first:
//   - the folder is created, and a file is created in it, so an unwritable folder fails before any work;
//   - it is locked (flock on DIR/.polywall.lock), so a second command aimed at it fails at once;
//   - temporary files left there by processes that no longer exist are removed;
//   - its status.json is removed: until the command ends, the folder is an unfinished run.
// When the command ends, main() writes status.json into every folder it claimed: the command, the
// scenarios, the outputs (every complete file under the folder), and the exit status. A folder without
// one, or whose status is not 0, was left by a command that was killed or failed.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace polywall::store {

// The command line, for status.json and for the message another command gets while this one runs.
void set_command_line(int argc, char** argv);

// Exclusive for a command that owns the folder; shared for writers that coordinate among themselves
// (sweep shards claiming single runs of one sweep folder), which still keeps an exclusive writer out.
enum class Sharing { exclusive, shared };

// Whether the command writes run files (trajectory.npy, metrics.json, ...: `polywall run`) into the folder,
// or leaves them as it found them (render and report, which only read runs and add figures). A command of
// the second kind that fails puts back the status.json it found, when that said exit 0, with a
// "failed_since" note: the runs are as complete as they were, and are still reused.
enum class RunFiles { written, untouched };

// Claims `dir` as above for the rest of the process (the lock goes with the process, even on SIGKILL).
// Throws InputError (exit 2) when the folder can't be created or written, or is in use: "DIR is in use
// by pid N (polywall run ...)". `own_subfolders` (e.g. a sweep's "runs") hold files the caller accounts
// for itself, run by run: they are neither walked for stale temporary files nor listed one file at a
// time in status.json (which lists "runs/" instead), so a folder of a million runs costs nothing here.
void claim_output_folder(const std::string& dir, Sharing sharing = Sharing::exclusive,
                         RunFiles run_files = RunFiles::written,
                         const std::vector<std::string>& own_subfolders = {});

// Recorded in the status of every folder claimed.
void note_scenario(const Scenario& scenario);
// An output outside the claimed folders (a --video FILE elsewhere), listed by its path.
void note_output(const std::string& path);

// Writes status.json into every folder claimed exclusively; `error` is empty on success. (Shared folders
// have their own account of what is done: a sweep's claims and results.) Never throws: a status
// that can't be written leaves the folder unfinished, which is what a reader should conclude.
void write_statuses(int exit_status, const std::string& error);

// Whether `dir` holds the outputs of a command that finished with exit status 0, as its status.json
// said when this process claimed it (or says now, when it did not). Otherwise `why` says what it found.
bool folder_finished(const std::string& dir, std::string* why = nullptr);

// Removes "<name>.tmp-<pid>" files under `dir` (recursively, except in `skip`, subfolders of `dir`)
// whose process no longer exists. Returns how many it removed.
int remove_stale_temp_files(const std::string& dir, const std::vector<std::string>& skip = {});

}  // namespace polywall::store
