#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include "store/output_file.h"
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
  Prepared p{load_sweep(opt.sweep_file), {}, {}};
  p.plan = make_plan(p.def);
  p.dir = opt.out_dir.empty() ? default_out_dir(p.def) : opt.out_dir;
  ensure_directory((fs::path(p.dir) / "runs").string());
  write_file_atomic((fs::path(p.dir) / "plan.json").string(), plan_json(p.def, p.plan));
  return p;
}

// The runs this process simulates: its shard's, each run id once (two studies may resolve alike).
std::vector<const PlannedRun*> share_of(const Plan& plan, const std::optional<Shard>& shard) {
  std::vector<const PlannedRun*> out;
  std::set<std::string> seen;
  for (const PlannedRun& r : plan.runs)
    if ((!shard || r.index % shard->count == shard->index) && seen.insert(r.run_id).second) out.push_back(&r);
  return out;
}

class Pool {
 public:
  Pool(const std::string& dir, const SweepOptions& opt, const SweepProgressFn& progress,
       SweepProgress& counts)
      : dir_(dir), opt_(opt), progress_(progress), counts_(counts) {}

  // Simulates every run of `todo` not done yet; returns those another live process holds.
  std::vector<const PlannedRun*> run(const std::vector<const PlannedRun*>& todo, int jobs) {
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
  void work(const std::vector<const PlannedRun*>& todo) {
    for (size_t i; (i = next_++) < todo.size();) {
      const PlannedRun& r = *todo[i];
      // Nothing may escape a worker thread: a run that fails is counted and named, and the others go on.
      try {
        ensure_directory(run_dir(dir_, r.run_id));
        std::optional<Claim> claim = Claim::acquire(claim_path(dir_, r.run_id));
        if (!claim) {
          std::lock_guard lock(mu_);
          held_.push_back(&r);
          continue;
        }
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
        if (first_failure_.empty())
          first_failure_ = fmt::format("run {} ({}): {}", r.index, r.run_id, e.what());
        if (progress_) progress_(SweepEvent::run_finished, counts_);
      }
    }
  }

  const std::string& dir_;
  const SweepOptions& opt_;
  const SweepProgressFn& progress_;
  SweepProgress& counts_;
  std::atomic<size_t> next_{0};
  std::mutex mu_;
  std::vector<const PlannedRun*> held_;
  std::string first_failure_;
};

// Kept trajectories stream to their files, but `jobs` of the largest runs still share the machine's memory:
// refuse, before any run, when they would not fit (store::check_resources).
void check_memory(const std::vector<const PlannedRun*>& todo, int jobs, int save_every) {
  if (todo.empty()) return;
  const PlannedRun* largest = *std::max_element(todo.begin(), todo.end(), [&](auto* a, auto* b) {
    return estimate_run_bytes(a->scenario, a->scenario.steps, save_every, FrameStorage::streamed) <
           estimate_run_bytes(b->scenario, b->scenario.steps, save_every, FrameStorage::streamed);
  });
  store::check_resources(largest->scenario, largest->scenario.steps, save_every,
                         static_cast<size_t>(std::min<size_t>(jobs, todo.size())), "",
                         FrameStorage::streamed);
}

std::vector<json> read_records(const std::string& dir, const Plan& plan, std::vector<int>& missing) {
  std::vector<json> records;
  for (const PlannedRun& r : plan.runs) {
    std::optional<json> rec = read_run_metrics(dir, r.run_id);
    if (!rec) missing.push_back(r.index);
    records.push_back(rec ? std::move(*rec) : json::object());
  }
  return records;
}

std::string write_tables(const Prepared& p, const std::vector<json>& records) {
  const std::string results = (fs::path(p.dir) / "results.csv").string();
  write_file_atomic((fs::path(p.dir) / "timings.csv").string(), timings_csv(p.def, p.plan, records));
  write_file_atomic(results, results_csv(p.def, p.plan, records));
  return results;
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
  std::vector<const PlannedRun*> todo;
  SweepProgress counts;
  counts.planned = static_cast<int>(p.plan.runs.size());
  for (const PlannedRun* r : share_of(p.plan, opt.shard)) {
    counts.share++;
    if (!opt.force && is_done(p.dir, r->run_id, opt)) {
      counts.found_done++;
      // A process killed between writing a run and releasing it left its claim: taking a dead claim
      // over and releasing it at once clears it (a live holder's stays).
      const std::string claim = claim_path(p.dir, r->run_id);
      if (std::error_code ec; fs::exists(claim, ec)) Claim::acquire(claim);
    } else {
      todo.push_back(r);
    }
  }
  counts.to_simulate = static_cast<int>(todo.size());
  if (progress) progress(SweepEvent::planned, counts);

  const int jobs =
      opt.jobs > 0 ? opt.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (opt.keep_trajectories) check_memory(todo, jobs, opt.save_every);
  Pool pool(p.dir, opt, progress, counts);
  std::vector<const PlannedRun*> held = pool.run(todo, jobs);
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
  std::vector<int> missing;
  const std::vector<json> records = read_records(p.dir, p.plan, missing);
  if (!missing.empty())
    throw RuntimeError(fmt::format("{} runs vanished from {} while the sweep ran", missing.size(), p.dir));
  summary.results_csv = write_tables(p, records);
  return summary;
}

SweepSummary merge_sweep(const SweepOptions& opt) {
  Prepared p = prepare(opt);
  std::vector<int> missing;
  const std::vector<json> records = read_records(p.dir, p.plan, missing);
  if (!missing.empty()) {
    std::string which;
    if (std::optional<int> n = read_shard_count(p.dir)) {
      std::set<int> shards;
      for (int i : missing) shards.insert(i % *n);
      std::vector<std::string> names;
      for (int s : shards) names.push_back(fmt::format("{}/{}", s, *n));
      which = fmt::format(" (shards {})", fmt::join(names, ", "));
    }
    std::vector<int> first(missing.begin(), missing.begin() + std::min<size_t>(missing.size(), 10));
    throw RuntimeError(
        fmt::format("{} of {} runs are missing from {}{}: indices {}{}; run those shards "
                    "(or the whole sweep) again, then --merge",
                    missing.size(), p.plan.runs.size(), (fs::path(p.dir) / "runs").string(), which,
                    fmt::join(first, ", "), missing.size() > first.size() ? ", ..." : ""));
  }
  SweepSummary summary{p.dir, write_tables(p, records), {}};
  summary.counts.planned = summary.counts.share = summary.counts.found_done =
      static_cast<int>(p.plan.runs.size());
  return summary;
}

}  // namespace polywall::sweep
