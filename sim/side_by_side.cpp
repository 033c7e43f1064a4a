#include "sim/side_by_side.h"

#include <algorithm>
#include <exception>
#include <thread>
#include <vector>

namespace polywall {

void run_side_by_side(int count, int threads, const std::function<void(int, int)>& run) {
  if (threads <= 0) threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (threads == 1 || count < 2) {
    for (int i = 0; i < count; ++i) run(i, threads);
    return;
  }
  const auto share = [&](int i) { return std::max(1, threads / count + (i < threads % count ? 1 : 0)); };
  std::vector<std::exception_ptr> failures(count);
  std::vector<std::thread> pool;
  for (int i = 0; i < count; ++i)
    pool.emplace_back([&, i] {
      try {
        run(i, share(i));
      } catch (...) {
        failures[i] = std::current_exception();
      }
    });
  for (auto& t : pool) t.join();
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
}

}  // namespace polywall
