// A few threads kept for one simulation's whole run, so that splitting a step costs a wake-up and a
// barrier, not a thread start. The robots are split into contiguous index ranges, one per part; every
// input term is summed per robot in a fixed order whatever the split (sim/forces.h says how), and
// reductions run over fixed blocks in a fixed order, so results are the same bits for any thread count.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace polywall {

// Robots lo .. hi-1 (index = id - 1).
struct RobotRange {
  int lo = 0, hi = 0;
  int size() const { return hi - lo; }
  bool contains(int i) const { return i >= lo && i < hi; }
};

class StepPool {
 public:
  // `threads` >= 1: the caller's thread is part 0, and threads - 1 workers are started.
  explicit StepPool(int threads);
  ~StepPool();
  StepPool(const StepPool&) = delete;
  StepPool& operator=(const StepPool&) = delete;

  int size() const { return static_cast<int>(workers_.size()) + 1; }
  // Calls f(part) for every part 0 .. size()-1 at once, part 0 on this thread; returns when all are done.
  // f must not throw (the numeric core does not).
  void run(const std::function<void(int)>& f);

 private:
  void work(int part);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable wake_, done_;
  const std::function<void(int)>* job_ = nullptr;
  long long generation_ = 0;  // counts jobs, so a worker runs each one once
  int pending_ = 0;           // workers still on the current job
  bool stop_ = false;
};

// [0, n) split into `parts` ranges of near-equal size, part q's first.
inline RobotRange even_range(int n, int parts, int q) {
  const long long lo = static_cast<long long>(n) * q / parts,
                  hi = static_cast<long long>(n) * (q + 1) / parts;
  return {static_cast<int>(lo), static_cast<int>(hi)};
}

// Calls f(part, range) over [0, n), split across the pool's parts (all on this thread without a pool).
template <class F>
void for_ranges(StepPool* pool, int n, F&& f) {
  if (!pool || pool->size() == 1) return f(0, RobotRange{0, n});
  pool->run([&](int q) { f(q, even_range(n, pool->size(), q)); });
}

// Robots per block of a split sum: partial sums over fixed blocks, added in block order, give the same
// bits for any thread count. A swarm of up to this many robots is one block, summed as one loop would.
inline constexpr int kSumBlock = 4096;

// sum over the fixed blocks of [0, n) of partial(range), in block order.
template <class F>
double block_sum(StepPool* pool, int n, F&& partial) {
  const int blocks = std::max(1, (n + kSumBlock - 1) / kSumBlock);
  std::vector<double> sums(blocks, 0.0);
  for_ranges(pool, blocks, [&](int, RobotRange b) {
    for (int k = b.lo; k < b.hi; ++k)
      sums[k] = partial(RobotRange{k * kSumBlock, std::min(n, (k + 1) * kSumBlock)});
  });
  double total = 0;
  for (double s : sums) total += s;
  return total;
}

}  // namespace polywall
