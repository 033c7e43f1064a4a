// Starting programs from the tests: polywall as a user runs it (run_polywall), and the tools that check
// what it wrote (ffprobe, Chromium, python3, bash: run_process). Arguments go to the program as they are,
// with no shell between, so a path or a text needs no quoting whatever it holds.
#pragma once

#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

// Defined when the tests, and so the polywall they run, are built with AddressSanitizer (make
// test-sanitize), whose shadow memory does not fit an address-space or data limit. gcc says so by
// __SANITIZE_ADDRESS__, clang 14 by __has_feature only.
#if defined(__SANITIZE_ADDRESS__)
#define POLYWALL_TEST_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define POLYWALL_TEST_ASAN 1
#endif
#endif

namespace polywall::testing {

// One argument: text, or a path (taken as its string).
struct Arg {
  std::string text;
  Arg(const char* t) : text(t) {}
  Arg(std::string t) : text(std::move(t)) {}
  Arg(const std::filesystem::path& p) : text(p.string()) {}
};
using Args = std::vector<Arg>;

struct ProcessOptions {
  std::filesystem::path cwd{};                             // empty: the test's own working folder
  std::vector<std::pair<std::string, std::string>> env{};  // set on top of the test's environment
  // Limits the program runs under (setrlimit, soft and hard), e.g. {RLIMIT_FSIZE, 20 * 1024}.
  std::vector<std::pair<int, unsigned long>> limits{};
  std::optional<unsigned> user{};  // run as this uid (and gid), without supplementary groups: root only
  int timeout_seconds = 0;         // > 0: the program and its children are killed (SIGKILL) after this
};

struct ProcessResult {
  int code = -1;    // the exit code; -1 when a signal ended it; 127 when it could not be started
  int signal = 0;   // the signal that ended it (SIGKILL after a timeout), 0 when it exited
  std::string out;  // its stdout
  std::string err;  // its stderr (with "cannot start ..." when it could not be started)
  std::string output() const { return out + err; }  // both, for messages a test looks for anywhere
};

// A program started and not yet waited for; its stdin is /dev/null. The destructor kills and reaps it
// if nobody waited, so a failed assertion never leaves one behind.
class Process {
 public:
  Process(const Args& argv, const ProcessOptions& options);
  Process(Process&& other) noexcept;
  Process& operator=(Process&&) = delete;
  ~Process();
  pid_t pid() const { return pid_; }
  ProcessResult wait();   // waits for it to end (or for the timeout) and reads what it printed
  void kill(int signal);  // sends `signal` to it

 private:
  pid_t pid_ = -1;
  int timeout_seconds_ = 0;
  std::filesystem::path out_, err_;  // its stdout and stderr, kept in files until wait()
};

// `argv[0]` is looked up on PATH (the PATH of options.env, when it sets one).
Process start_process(const Args& argv, const ProcessOptions& options = {});
ProcessResult run_process(const Args& argv, const ProcessOptions& options = {});

// The polywall binary of this build, and the same two ways to run it: `args` follow the binary's path.
const std::string& polywall_exe();
Process start_polywall(const Args& args, const ProcessOptions& options = {});
ProcessResult run_polywall(const Args& args, const ProcessOptions& options = {});

}  // namespace polywall::testing
