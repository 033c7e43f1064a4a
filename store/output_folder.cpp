#include "store/output_folder.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <regex>
#include <thread>

#include "store/output_file.h"

namespace polywall::store {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kLockName = ".polywall.lock";
constexpr const char* kStatusName = "status.json";

struct Claim {
  std::string dir;
  Sharing sharing = Sharing::exclusive;
  int lock_fd = -1;
  std::optional<json> previous_status;  // status.json as found at the claim
  RunFiles run_files = RunFiles::written;
  std::vector<std::string> own;  // subfolders the caller accounts for (claim_output_folder)
};

// The process's claims and what its status records: one command per process, so plain statics.
std::vector<Claim>& claims() {
  static std::vector<Claim> c;
  return c;
}
std::vector<std::string> command_line;
json scenarios = json::array();
std::vector<std::string> outside_outputs;

std::string joined_command() { return fmt::format("{}", fmt::join(command_line, " ")); }

std::optional<json> read_status(const fs::path& dir) {
  std::ifstream in(dir / kStatusName);
  if (!in) return std::nullopt;
  try {
    return json::parse(in);
  } catch (const json::exception&) {
    return json(nullptr);  // present but unreadable: not a finished run
  }
}

// Whether a status says its command finished with exit status 0.
bool finished(const std::optional<json>& st) {
  return st && st->is_object() && st->value("exit_status", json()).is_number_integer() &&
         (*st)["exit_status"].get<int>() == 0;
}

void write_status(const std::string& dir, const json& st) {
  try {
    write_file_atomic((fs::path(dir) / kStatusName).string(), st.dump(2) + "\n");
  } catch (const std::exception&) {
    // Left without a status, the folder reads as unfinished: true enough for a command that failed.
  }
}

// A file can be created there: catches read-only mounts and permissions alike, and is true for root
// in a folder whose mode alone says read-only (root can write there).
void check_writable(const fs::path& dir) {
  const fs::path probe = dir / fmt::format(".polywall-probe.tmp-{}", ::getpid());
  const int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0)
    throw InputError(fmt::format("output folder {} is not writable: {}", dir.string(), std::strerror(errno)));
  ::close(fd);
  ::unlink(probe.c_str());
}

// Who holds the lock, as the holder wrote it; it may still be writing it, so a few tries.
std::string lock_holder(int fd) {
  for (int attempt = 0; attempt < 20; ++attempt) {
    char buf[4096];
    const ssize_t n = ::pread(fd, buf, sizeof buf - 1, 0);
    if (n > 0) {
      std::string text(buf, static_cast<size_t>(n));
      if (auto nl = text.find('\n'); nl != std::string::npos)
        return fmt::format("pid {} ({})", text.substr(0, nl),
                           text.substr(nl + 1, text.find('\n', nl + 1) - nl - 1));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return "another polywall process";
}

int lock_folder(const fs::path& dir, Sharing sharing) {
  const fs::path path = dir / kLockName;
  // Close-on-exec: an ffmpeg child must not inherit the lock and keep it after polywall is gone.
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(fmt::format("cannot lock {}: {}", path.string(), std::strerror(errno)));
  if (::flock(fd, (sharing == Sharing::exclusive ? LOCK_EX : LOCK_SH) | LOCK_NB) != 0) {
    const int err = errno;
    std::string holder = err == EWOULDBLOCK ? lock_holder(fd) : std::string();
    ::close(fd);
    if (err == EWOULDBLOCK) throw InputError(fmt::format("{} is in use by {}", dir.string(), holder));
    throw InputError(fmt::format("cannot lock {}: {}", path.string(), std::strerror(err)));
  }
  {  // a shared holder writes itself too: whoever is named last is one of the folder's users
    const std::string me = fmt::format("{}\n{}\n", ::getpid(), joined_command());
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size()))
      throw RuntimeError(fmt::format("cannot write {}: {}", path.string(), std::strerror(errno)));
  }
  return fd;
}

bool same_folder(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  return fs::weakly_canonical(a, ec) == fs::weakly_canonical(b, ec);
}

bool inside(const fs::path& file, const fs::path& dir) {
  std::error_code ec;
  const std::string f = fs::weakly_canonical(file, ec).string(),
                    d = fs::weakly_canonical(dir, ec).string() + "/";
  return f.rfind(d, 0) == 0;
}

bool process_gone(long pid) { return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH; }

// Whether the walk is at one of `skip`, the subfolders of `dir` it must not enter.
bool skipped(const fs::recursive_directory_iterator& it, const std::vector<std::string>& skip) {
  return it.depth() == 0 && it->is_directory() &&
         std::find(skip.begin(), skip.end(), it->path().filename().string()) != skip.end();
}

// Every complete file under `dir`: not the lock, the status, nor a temporary; each of `own` as "own/".
std::vector<std::string> complete_files(const fs::path& dir, const std::vector<std::string>& own) {
  static const std::regex temp(R"(.*\.tmp-[0-9]+$)");
  std::vector<std::string> out;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (skipped(it, own)) {
      out.push_back(it->path().filename().string() + "/");
      it.disable_recursion_pending();
      continue;
    }
    if (!it->is_regular_file()) continue;
    const std::string name = it->path().filename().string();
    if (name == kLockName || name == kStatusName || std::regex_match(name, temp)) continue;
    out.push_back(fs::relative(it->path(), dir).string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void set_command_line(int argc, char** argv) {
  command_line.assign(argv, argv + argc);
  if (!command_line.empty()) command_line[0] = "polywall";
}

int remove_stale_temp_files(const std::string& dir, const std::vector<std::string>& skip) {
  static const std::regex temp(R"(.*\.tmp-([0-9]{1,10})$)");  // a pid: 10 digits fit a long
  std::vector<fs::path> stale;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(dir, ec); !ec && it != fs::recursive_directory_iterator();
       it.increment(ec)) {
    if (skipped(it, skip)) {
      it.disable_recursion_pending();
      continue;
    }
    std::smatch m;
    const std::string name = it->path().filename().string();
    if (it->is_regular_file() && std::regex_match(name, m, temp) && process_gone(std::stol(m[1].str())))
      stale.push_back(it->path());
  }
  for (const auto& p : stale) fs::remove(p, ec);
  return static_cast<int>(stale.size());
}

void claim_output_folder(const std::string& dir, Sharing sharing, RunFiles run_files,
                         const std::vector<std::string>& own) {
  for (const Claim& c : claims())
    if (same_folder(c.dir, dir)) return;  // already ours
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(fmt::format("cannot create output folder {}: {}", dir, ec.message()));
  check_writable(dir);
  Claim claim{dir, sharing, lock_folder(dir, sharing), std::nullopt, run_files, own};
  remove_stale_temp_files(dir, own);
  if (sharing == Sharing::exclusive) {
    claim.previous_status = read_status(dir);
    fs::remove(fs::path(dir) / kStatusName, ec);
  }
  claims().push_back(std::move(claim));
}

void note_scenario(const Scenario& sc) { scenarios.push_back({{"name", sc.name}, {"hash", sc.hash}}); }

void note_output(const std::string& path) { outside_outputs.push_back(path); }

void write_statuses(int exit_status, const std::string& error) {
  for (const Claim& c : claims()) {
    if (c.sharing == Sharing::shared) continue;  // one sharer's end is not the folder's
    json st;
    if (exit_status != 0 && c.run_files == RunFiles::untouched && finished(c.previous_status)) {
      // The runs this command found are as complete as before: their status stays, with a note of what
      // failed since, so that the next render or report still reuses them.
      st = *c.previous_status;
      st["failed_since"] = {{"command", command_line.size() > 1 ? command_line[1] : ""},
                            {"exit_status", exit_status},
                            {"error", error}};
      write_status(c.dir, st);
      continue;
    }
    st["command"] = command_line.size() > 1 ? command_line[1] : "";
    st["arguments"] = command_line.size() > 2
                          ? std::vector<std::string>(command_line.begin() + 2, command_line.end())
                          : std::vector<std::string>{};
    st["scenarios"] = scenarios;
    st["outputs"] = complete_files(c.dir, c.own);
    std::vector<std::string> elsewhere;
    for (const std::string& o : outside_outputs)
      if (!inside(o, c.dir)) elsewhere.push_back(o);
    if (!elsewhere.empty()) st["outputs_elsewhere"] = elsewhere;
    st["exit_status"] = exit_status;
    if (!error.empty()) st["error"] = error;
    write_status(c.dir, st);
  }
}

bool folder_finished(const std::string& dir, std::string* why) {
  std::optional<json> st;
  bool claimed = false;
  for (const Claim& c : claims())
    if (same_folder(c.dir, dir)) st = c.previous_status, claimed = true;
  if (!claimed) st = read_status(dir);
  auto say = [&](std::string what) {
    if (why) *why = std::move(what);
    return false;
  };
  if (!st)
    return say(fmt::format("{} has no {}: a command there was killed or never finished", dir, kStatusName));
  if (!st->is_object() || !st->value("exit_status", json()).is_number_integer())
    return say(fmt::format("{}/{} is unreadable", dir, kStatusName));
  if (const int code = (*st)["exit_status"].get<int>(); code != 0)
    return say(fmt::format("{}/{} says polywall {} failed (exit {})", dir, kStatusName,
                           st->value("command", std::string("?")), code));
  return true;
}

}  // namespace polywall::store
