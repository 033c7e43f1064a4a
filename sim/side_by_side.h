// Runs side by side (the methods of simulate_methods, the contenders of simulate_contenders): one thread
// each, the threads beyond one per run shared out so that each run splits its own steps, which never
// changes its bits.
#pragma once

#include <functional>

namespace polywall {

// Calls run(i, threads_i) for i in 0..count-1: in turn on this thread with every thread when `threads` is 1
// or there is one run, else each on its own thread with an equal share of `threads` (0: one per core), the
// first ones one more when they do not divide. A failure is carried out of its thread and the first one
// rethrown here, once every thread has stopped.
void run_side_by_side(int count, int threads, const std::function<void(int i, int threads)>& run);

}  // namespace polywall
