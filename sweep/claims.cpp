#include "sweep/claims.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <set>
#include <sstream>

#include "scenario/scenario.h"

namespace polywall::sweep {

namespace {

// Field 22 of /proc/PID/stat, after the command name (which may hold spaces, so count from its ')').
unsigned long long start_time(long pid) {
  std::ifstream in(fmt::format("/proc/{}/stat", pid));
  std::string stat((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = stat.rfind(')');
  if (close == std::string::npos) return 0;
  std::istringstream rest(stat.substr(close + 2));
  std::string field;
  for (int i = 3; i < 22 && rest >> field;) ++i;
  unsigned long long t = 0;
  rest >> t;
  return t;
}

std::string host_name() {
  char buf[256] = {};
  if (::gethostname(buf, sizeof buf - 1) != 0) return "unknown-host";
  return buf;
}

std::string text_of(const Claimant& c) { return fmt::format("{} {} {}\n", c.host, c.pid, c.start); }

std::optional<Claimant> read_claim(const std::string& path, std::string& raw) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  raw.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  Claimant c;
  std::istringstream fields(raw);
  // Unreadable: half-written by a claimer that died at once; judged dead after a grace period.
  if (!(fields >> c.host >> c.pid >> c.start)) c = Claimant{this_process().host, 0, 0};
  return c;
}

// O_EXCL: atomic on local file systems and on NFSv3 and later, which shared cluster folders are.
bool create_exclusive(const std::string& path, const std::string& text) {
  const int fd = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) {
    if (errno == EEXIST) return false;
    throw ScenarioError(fmt::format("{}: cannot create the claim file: {}", path, std::strerror(errno)));
  }
  const bool ok = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  ::close(fd);
  if (!ok) throw RuntimeError(fmt::format("{}: cannot write the claim file", path));
  return true;
}

// The claims this process holds, for the heartbeat.
std::mutex& held_mutex() {
  static std::mutex mu;
  return mu;
}
std::set<std::string>& held_claims() {
  static std::set<std::string> held;
  return held;
}

// How long ago the claim file was last written or refreshed (0 when it cannot be told).
std::chrono::seconds file_age(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return {};
  const auto now = std::chrono::system_clock::now().time_since_epoch();
  return std::max(std::chrono::seconds(0), std::chrono::duration_cast<std::chrono::seconds>(now) -
                                               std::chrono::seconds(st.st_mtim.tv_sec));
}

}  // namespace

Claimant this_process() {
  static const Claimant self{host_name(), static_cast<long>(::getpid()), start_time(::getpid())};
  return self;
}

bool is_alive(const Claimant& c, std::chrono::seconds age, std::chrono::seconds timeout) {
  if (c.host != this_process().host) return age <= timeout;
  if (c.pid <= 0) return false;
  if (::kill(static_cast<pid_t>(c.pid), 0) != 0 && errno == ESRCH) return false;
  return c.start == 0 || start_time(c.pid) == c.start;
}

std::optional<Claim> Claim::acquire(const std::string& path, std::chrono::seconds timeout) {
  const std::string mine = text_of(this_process());
  for (int attempt = 0; attempt < 3; ++attempt) {
    if (create_exclusive(path, mine)) return Claim(path);
    std::string raw;
    std::optional<Claimant> holder = read_claim(path, raw);
    // A half-written claim may be a claimer still writing it: give it a moment before judging it.
    if (holder && holder->pid == 0) ::usleep(50'000), holder = read_claim(path, raw);
    if (!holder) continue;  // released meanwhile: try again
    if (is_alive(*holder, file_age(path), timeout)) return std::nullopt;
    // Dead. One taker per dead claim: whoever creates the marker named after its contents removes it.
    const std::string marker = fmt::format("{}.takeover-{:x}", path, std::hash<std::string>{}(raw));
    if (!create_exclusive(marker, mine)) return std::nullopt;
    std::string again;
    if (read_claim(path, again) && again == raw) ::unlink(path.c_str());
    ::unlink(marker.c_str());
  }
  return std::nullopt;
}

Claim::Claim(std::string path) : path_(std::move(path)) {
  std::lock_guard lock(held_mutex());
  held_claims().insert(path_);
}

Claim::~Claim() {
  if (path_.empty()) return;
  {
    std::lock_guard lock(held_mutex());
    held_claims().erase(path_);
  }
  ::unlink(path_.c_str());
}

ClaimHeartbeat::ClaimHeartbeat(std::chrono::milliseconds interval) {
  thread_ = std::thread([this, interval] {
    std::unique_lock lock(mu_);
    while (!stop_.wait_for(lock, interval, [this] { return stopping_; })) {
      std::lock_guard held(held_mutex());
      for (const std::string& path : held_claims()) ::utimensat(AT_FDCWD, path.c_str(), nullptr, 0);
    }
  });
}

ClaimHeartbeat::~ClaimHeartbeat() {
  {
    std::lock_guard lock(mu_);
    stopping_ = true;
  }
  stop_.notify_all();
  thread_.join();
}

}  // namespace polywall::sweep
