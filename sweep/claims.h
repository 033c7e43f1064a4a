// Claims: two processes (threads of one sweep, shards on several machines sharing the folder) never
// simulate the same run at once. A claim is a file created atomically (O_EXCL); it holds the claimer's
// host, pid and the pid's start time, so that a claim left by a dead process on this host is taken over.
#pragma once

#include <optional>
#include <string>

namespace polywall::sweep {

// Who holds a claim. `start` tells a live pid from a later process that reused it.
struct Claimant {
  std::string host;
  long pid = 0;
  unsigned long long start = 0;  // the process's start time in clock ticks since boot (/proc/PID/stat)
};

Claimant this_process();
// False only when the claimant is on this host and its process is gone (or its pid now belongs to a
// process started later). Claims from other hosts are presumed alive.
bool is_alive(const Claimant& c);

// A held claim; released (its file removed) when destroyed.
class Claim {
 public:
  // Claims `path`, taking it over when its holder is dead. Nothing when a live process holds it.
  // Throws ScenarioError when the folder refuses the file.
  static std::optional<Claim> acquire(const std::string& path);
  Claim(Claim&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  Claim& operator=(Claim&&) = delete;
  ~Claim();

 private:
  explicit Claim(std::string path) : path_(std::move(path)) {}
  std::string path_;
};

}  // namespace polywall::sweep
