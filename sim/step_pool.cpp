#include "sim/step_pool.h"

namespace polywall {

StepPool::StepPool(int threads) {
  for (int q = 1; q < threads; ++q) workers_.emplace_back([this, q] { work(q); });
}

StepPool::~StepPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& t : workers_) t.join();
}

void StepPool::run(const std::function<void(int)>& f) {
  if (workers_.empty()) return f(0);
  {
    std::lock_guard lock(mutex_);
    job_ = &f;
    pending_ = static_cast<int>(workers_.size());
    generation_++;
  }
  wake_.notify_all();
  f(0);
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  job_ = nullptr;
}

void StepPool::work(int part) {
  long long seen = 0;
  for (;;) {
    const std::function<void(int)>* job;
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      job = job_;
    }
    (*job)(part);
    std::lock_guard lock(mutex_);
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace polywall
