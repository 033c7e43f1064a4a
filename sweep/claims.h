// Claims: two processes (threads of one sweep, shards on several machines sharing the folder) never
// simulate the same run at once. A claim is a file created atomically (O_EXCL); it holds the claimer's
// host, pid and the pid's start time, so that a claim left by a dead process on this host is taken over.
// A process on another host cannot be asked whether it lives: while it holds claims it refreshes their
// files' modification time every kClaimHeartbeat, and a claim from another host whose file is older than
// kClaimTimeout is taken over (its holder is presumed dead: a node that crashed or lost the file system).
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

namespace polywall::sweep {

// Who holds a claim. `start` tells a live pid from a later process that reused it.
struct Claimant {
  std::string host;
  long pid = 0;
  unsigned long long start = 0;  // the process's start time in clock ticks since boot (/proc/PID/stat)
};

Claimant this_process();
// How often a holder refreshes its claims, and how stale another host's claim must be to be taken over:
// ten heartbeats, so that clocks a few minutes apart or a file system that is slow to show a change do
// not make a live claim look dead.
constexpr std::chrono::seconds kClaimHeartbeat{60};
constexpr std::chrono::seconds kClaimTimeout{600};

// False when the claimant is on this host and its process is gone (or its pid now belongs to a process
// started later), or on another host and the claim file `age` is more than `timeout`.
bool is_alive(const Claimant& c, std::chrono::seconds age = {}, std::chrono::seconds timeout = kClaimTimeout);

// A held claim; released (its file removed) when destroyed.
class Claim {
 public:
  // Claims `path`, taking it over when its holder is dead. Nothing when a live process holds it.
  // Throws ScenarioError when the folder refuses the file.
  static std::optional<Claim> acquire(const std::string& path, std::chrono::seconds timeout = kClaimTimeout);
  Claim(Claim&& other) noexcept : path_(std::move(other.path_)) { other.path_.clear(); }
  Claim& operator=(Claim&&) = delete;
  ~Claim();

 private:
  explicit Claim(std::string path);
  std::string path_;
};

// While it lives, a thread refreshes the modification time of every claim this process holds, every
// `interval`, so that other hosts see them alive.
class ClaimHeartbeat {
 public:
  explicit ClaimHeartbeat(std::chrono::milliseconds interval = kClaimHeartbeat);
  ClaimHeartbeat(const ClaimHeartbeat&) = delete;
  ClaimHeartbeat& operator=(const ClaimHeartbeat&) = delete;
  ~ClaimHeartbeat();

 private:
  std::mutex mu_;
  std::condition_variable stop_;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace polywall::sweep
