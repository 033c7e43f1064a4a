#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <thread>

#include "store/output_file.h"
#include "store/output_folder.h"
#include "store/output_path.h"
#include "store/store.h"
#include "sweep/claims.h"
#include "sweep/results.h"
#include "sweep/run_one.h"
#include "sweep/sweep.h"

namespace polywall::sweep {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The shard count the shards wrote, so that a merge can name the shards whose runs are missing.
std::string shards_path(const std::string& dir) { return (fs::path(dir) / "shards.json").string(); }

std::optional<int> read_shard_count(const std::string& dir) {
  std::ifstream in(shards_path(dir));
  const json j = json::parse(in, nullptr, false);
  if (j.is_object() && j.contains("count") && j["count"].is_number_integer()) return j["count"].get<int>();
  return std::nullopt;
}

// A run is done when its metrics.json is whole and, when trajectories are kept, its trajectory.npy is
// there at the stride asked for (a diverged run keeps none).
bool is_done(const std::string& dir, const std::string& run_id, const SweepOptions& opt) {
  const std::optional<json> rec = read_run_metrics(dir, run_id);
  if (!rec || !opt.keep_trajectories || rec->value("status", "") == "diverged") return rec.has_value();
  std::error_code ec;
  return rec->value("save_every", 0) == opt.save_every && fs::exists(trajectory_path(dir, run_id), ec);
}

struct Prepared {
  SweepDef def;
  Plan plan;
  std::string dir;
};

Prepared prepare(const SweepOptions& opt) {
  Prepared p{load_sweep(opt.sweep_file, opt.max_runs), {}, {}};
  p.dir = opt.out_dir.empty() ? default_out_dir(p.def) : opt.out_dir;
  check_run_layout(p.dir);
  p.plan = make_plan(p.def, opt.jobs);
  ensure_directory((fs::path(p.dir) / "runs").string());
  write_plan_json((fs::path(p.dir) / "plan.json").string(), p.def, p.plan);
  return p;
}

// The runs this process simulates: its shard's, each run id once (two studies may resolve alike), in
// plan order. Only the shard's own indices are looked at; 16 bytes a run while sorting.
std::vector<size_t> share_of(const Plan& plan, const std::optional<Shard>& shard) {
  const size_t step = shard ? static_cast<size_t>(shard->count) : 1, first = shard ? shard->index : 0;
  std::vector<std::pair<std::uint64_t, size_t>> by_id;
  for (size_t i = first; i < plan.size(); i += step) by_id.emplace_back(plan.ids[i], i);
  std::sort(by_id.begin(), by_id.end());
  std::vector<size_t> out;
  for (size_t k = 0; k < by_id.size(); ++k)
    if (k == 0 || by_id[k].first != by_id[k - 1].first) out.push_back(by_id[k].second);
  std::sort(out.begin(), out.end());
  return out;
}

class Pool {
 public:
  Pool(const Prepared& p, const SweepOptions& opt, const SweepProgressFn& progress, SweepProgress& counts)
      : p_(p), dir_(p.dir), opt_(opt), progress_(progress), counts_(counts) {}

  // Simulates every run of `todo` not done yet; returns those another live process holds.
  std::vector<size_t> run(const std::vector<size_t>& todo, int jobs) {
    next_ = 0;
    held_.clear();
    std::vector<std::thread> threads;
    for (int t = 0; t < std::max(1, std::min<int>(jobs, static_cast<int>(todo.size()))); ++t)
      threads.emplace_back([&] { work(todo); });
    for (auto& t : threads) t.join();
    return held_;
  }
  const std::string& first_failure() const { return first_failure_; }

 private:
  void work(const std::vector<size_t>& todo) {
    for (size_t i; (i = next_++) < todo.size();) {
      // Nothing may escape a worker thread: a run that fails is counted and named, and the others go on.
      const std::string id = run_id_text(p_.plan.ids[todo[i]]);
      try {
        const PlannedRun r = planned_run(p_.def, p_.plan, todo[i]);
        ensure_directory(run_dir(dir_, r.run_id));
        std::optional<Claim> claim = Claim::acquire(claim_path(dir_, r.run_id));
        if (!claim) {
          std::lock_guard lock(mu_);
          held_.push_back(todo[i]);
          continue;
        }
        // What a killed writer of this run left (runs/ is not walked whole: store::claim_output_folder).
        store::remove_stale_temp_files(run_dir(dir_, r.run_id));
        // Another process may have finished it between the plan's look and the claim.
        if (!opt_.force && is_done(dir_, r.run_id, opt_)) {
          std::lock_guard lock(mu_);
          counts_.found_done++;
          counts_.to_simulate--;
          if (progress_) progress_(SweepEvent::run_finished, counts_);
          continue;
        }
        write_file_atomic(run_dir(dir_, r.run_id) + "/scenario.json", r.resolved.dump(2) + "\n");
        const json record = simulate_run(
            r, opt_.keep_trajectories ? trajectory_path(dir_, r.run_id) : std::string(), opt_.save_every);
        write_file_atomic(metrics_path(dir_, r.run_id), record.dump(2) + "\n");
        std::lock_guard lock(mu_);
        counts_.simulated++;
        if (record["status"] == "diverged") counts_.diverged++;
        if (progress_) progress_(SweepEvent::run_finished, counts_);
      } catch (const std::exception& e) {
        std::lock_guard lock(mu_);
        counts_.failed++;
        if (first_failure_.empty()) first_failure_ = fmt::format("run {} ({}): {}", todo[i], id, e.what());
        if (progress_) progress_(SweepEvent::run_finished, counts_);
      }
    }
  }

  const Prepared& p_;
  const std::string& dir_;
  const SweepOptions& opt_;
  const SweepProgressFn& progress_;
  SweepProgress& counts_;
  std::atomic<size_t> next_{0};
  std::mutex mu_;
  std::vector<size_t> held_;
  std::string first_failure_;
};

// Kept trajectories stream to their files, but `jobs` of the largest runs still share the machine's memory:
// refuse, before any run, when they would not fit (store::check_resources).
void check_memory(const Prepared& p, const std::vector<size_t>& todo, int jobs, int save_every) {
  std::optional<PlannedRun> largest;
  size_t most = 0;
  for (size_t i : todo) {
    PlannedRun r = planned_run(p.def, p.plan, i);
    const size_t bytes = estimate_run_bytes(r.scenario, r.scenario.steps, save_every, FrameStorage::streamed);
    if (!largest || bytes > most) most = bytes, largest = std::move(r);
  }
  if (!largest) return;
  // A run's scenario is its contender alone, so its one contender carries the run's own control.
  const std::vector<Contender> at_once(std::min<size_t>(jobs, todo.size()),
                                       largest->scenario.contenders.front());
  store::check_resources(largest->scenario, at_once, largest->scenario.steps, save_every, "",
                         FrameStorage::streamed);
}

// "shards 1/3, 2/3", or "37 shards: 1/1000, 5/1000, ... and 27 more".
std::string missing_shards(const MissingRuns& m) {
  std::vector<std::string> names;
  size_t count = 0;
  const size_t n = m.shard_missing.size();
  for (size_t k = 0; k < n; ++k)
    if (m.shard_missing[k] && count++ < MissingRuns::kFirstMissing)
      names.push_back(fmt::format("{}/{}", k, n));
  if (count == 0) return "";
  if (count <= MissingRuns::kFirstMissing) return fmt::format(" (shards {})", fmt::join(names, ", "));
  return fmt::format(" ({} shards: {} and {} more)", count, fmt::join(names, ", "),
                     count - MissingRuns::kFirstMissing);
}

}  // namespace

Shard parse_shard(const std::string& text) {
  Shard s;
  char slash = 0;
  size_t used = 0;
  try {
    s.index = std::stoi(text, &used);
    if (used < text.size()) slash = text[used];
    size_t rest = 0;
    s.count = std::stoi(text.substr(used + 1), &rest);
    if (slash != '/' || used + 1 + rest != text.size() || text[0] == '+' || text[used + 1] == '+') throw 0;
  } catch (...) {
    throw ScenarioError(fmt::format("--shard {}: expected K/N, e.g. 0/4", text));
  }
  if (s.count < 1 || s.index < 0 || s.index >= s.count)
    throw ScenarioError(fmt::format("--shard {}: expected 0 <= K < N", text));
  return s;
}

std::string default_out_dir(const SweepDef& def) { return path_inside("out/sweeps", def.name); }

SweepSummary run_sweep(const SweepOptions& opt, const SweepProgressFn& progress) {
  Prepared p = prepare(opt);
  if (opt.shard) write_file_atomic(shards_path(p.dir), json{{"count", opt.shard->count}}.dump() + "\n");
  std::vector<size_t> todo;
  SweepProgress counts;
  counts.planned = static_cast<int>(p.plan.size());
  for (size_t i : share_of(p.plan, opt.shard)) {
    const std::string id = run_id_text(p.plan.ids[i]);
    counts.share++;
    if (!opt.force && is_done(p.dir, id, opt)) {
      counts.found_done++;
      // A process killed between writing a run and releasing it left its claim: taking a dead claim
      // over and releasing it at once clears it (a live holder's stays).
      const std::string claim = claim_path(p.dir, id);
      if (::access(claim.c_str(), F_OK) == 0) Claim::acquire(claim);
    } else {
      todo.push_back(i);
    }
  }
  counts.to_simulate = static_cast<int>(todo.size());
  if (progress) progress(SweepEvent::planned, counts);

  const int jobs =
      opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (opt.keep_trajectories) check_memory(p, todo, jobs, opt.save_every);
  Pool pool(p, opt, progress, counts);
  const ClaimHeartbeat heartbeat;  // other hosts see this process's claims alive (sweep/claims.h)
  std::vector<size_t> held = pool.run(todo, jobs);
  // A whole sweep needs every run: wait for runs other processes hold, taking over any whose holder dies.
  while (!opt.shard && !held.empty() && counts.failed == 0) {
    counts.elsewhere = static_cast<int>(held.size());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    held = pool.run(held, jobs);
  }
  counts.elsewhere = static_cast<int>(held.size());
  if (progress) progress(SweepEvent::finished, counts);
  if (counts.failed > 0)
    throw RuntimeError(fmt::format("{} of {} runs failed; the first: {}", counts.failed, counts.to_simulate,
                                   pool.first_failure()));
  SweepSummary summary{p.dir, "", counts};
  if (opt.shard) return summary;
  const MissingRuns missing = write_tables(p.dir, p.def, p.plan, 0);
  if (missing.count)
    throw RuntimeError(fmt::format("{} runs vanished from {} while the sweep ran", missing.count, p.dir));
  summary.results_csv = (fs::path(p.dir) / "results.csv").string();
  return summary;
}

SweepSummary merge_sweep(const SweepOptions& opt) {
  Prepared p = prepare(opt);
  const MissingRuns missing = write_tables(p.dir, p.def, p.plan, read_shard_count(p.dir).value_or(0));
  if (missing.count)
    throw RuntimeError(fmt::format(
        "{} of {} runs are missing from {}{}: indices {}{}; run those shards "
        "(or the whole sweep) again, then --merge",
        missing.count, p.plan.size(), (fs::path(p.dir) / "runs").string(), missing_shards(missing),
        fmt::join(missing.first, ", "), missing.count > missing.first.size() ? ", ..." : ""));
  SweepSummary summary{p.dir, (fs::path(p.dir) / "results.csv").string(), {}};
  summary.counts.planned = summary.counts.share = summary.counts.found_done = static_cast<int>(p.plan.size());
  return summary;
}

}  // namespace polywall::sweep
