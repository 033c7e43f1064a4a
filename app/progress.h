// A progress bar on stderr for long work: shown only on a terminal and without --quiet.
#pragma once

#include <chrono>
#include <map>
#include <mutex>
#include <string>

namespace polywall::app {

class Progress {
 public:
  // `enabled` false makes every call a no-op (not a terminal, or --quiet).
  Progress(std::string label, bool enabled);
  ~Progress();
  // Reports `done` of `total` units for one named part of the work (e.g. a method); thread-safe.
  void update(const std::string& part, long long done, long long total);
  // Text shown after the bar (e.g. "2 failed"); thread-safe.
  void note(std::string text);
  // Clears the bar's line.
  void finish();

  static bool stderr_is_terminal();

 private:
  void draw();
  std::string label_;
  bool enabled_;
  std::mutex mu_;
  std::map<std::string, std::pair<long long, long long>> parts_;
  std::string note_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  bool drawn_ = false;
};

}  // namespace polywall::app
