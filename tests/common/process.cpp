// fork and execvp, with stdout and stderr going to files: a pipe would need reading while the program
// runs, or a program that prints much would block on it.
#include "tests/common/process.h"

#include <fcntl.h>
#include <grp.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace polywall::testing {
namespace {

namespace fs = std::filesystem;

// A new empty file in the temporary folder, for one of the program's outputs.
fs::path output_file(const char* stream) {
  std::string templ =
      (fs::temp_directory_path() / (std::string("polywall-test-") + stream + "-XXXXXX")).string();
  const int fd = ::mkstemp(templ.data());
  if (fd < 0) throw std::runtime_error("cannot make a file for a program's " + std::string(stream));
  ::close(fd);
  return templ;
}

std::string take_file(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  std::error_code ec;
  fs::remove(p, ec);
  return s.str();
}

// Ends the child with the shells' "cannot run" code, saying why on its stderr.
[[noreturn]] void child_failed(const std::string& program, const std::string& what) {
  const std::string msg = "cannot start " + program + ": " + what + ": " + std::strerror(errno) + "\n";
  [[maybe_unused]] const ssize_t n = ::write(STDERR_FILENO, msg.data(), msg.size());
  ::_exit(127);
}

// In the child, between fork and exec.
[[noreturn]] void exec_child(const std::vector<std::string>& argv, const ProcessOptions& o,
                             const fs::path& out, const fs::path& err) {
  const int fds[3] = {::open("/dev/null", O_RDONLY), ::open(out.c_str(), O_WRONLY | O_TRUNC),
                      ::open(err.c_str(), O_WRONLY | O_TRUNC)};
  for (int k = 0; k < 3; ++k) {
    if (fds[k] < 0 || ::dup2(fds[k], k) < 0) child_failed(argv[0], "redirect its input and output");
    if (fds[k] > 2) ::close(fds[k]);
  }
  if (o.timeout_seconds > 0) ::setpgid(0, 0);  // its own group, so a timeout ends its children too
  if (!o.cwd.empty() && ::chdir(o.cwd.c_str()) != 0) child_failed(argv[0], "cd " + o.cwd.string());
  for (const auto& [name, value] : o.env) ::setenv(name.c_str(), value.c_str(), 1);
  for (const auto& [resource, value] : o.limits) {
    const rlimit lim{value, value};
    if (::setrlimit(resource, &lim) != 0) child_failed(argv[0], "setrlimit");
  }
  if (o.user && (::setgroups(0, nullptr) != 0 || ::setgid(*o.user) != 0 || ::setuid(*o.user) != 0))
    child_failed(argv[0], "run as uid " + std::to_string(*o.user));
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execvp(args[0], args.data());
  child_failed(argv[0], "exec");
}

}  // namespace

Process::Process(const Args& argv, const ProcessOptions& options)
    : timeout_seconds_(options.timeout_seconds), out_(output_file("stdout")), err_(output_file("stderr")) {
  std::vector<std::string> text;
  for (const Arg& a : argv) text.push_back(a.text);
  if (text.empty()) throw std::invalid_argument("start_process: no program");
  std::fflush(nullptr);  // nothing buffered here is written twice by the child
  pid_ = ::fork();
  if (pid_ < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid_ == 0) exec_child(text, options, out_, err_);
  if (timeout_seconds_ > 0) ::setpgid(pid_, pid_);  // as the child does: whichever runs first
}

Process::Process(Process&& other) noexcept
    : pid_(std::exchange(other.pid_, -1)),
      timeout_seconds_(other.timeout_seconds_),
      out_(std::move(other.out_)),
      err_(std::move(other.err_)) {}

Process::~Process() {
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);
    ::waitpid(pid_, nullptr, 0);
  }
  std::error_code ec;
  if (!out_.empty()) fs::remove(out_, ec);
  if (!err_.empty()) fs::remove(err_, ec);
}

void Process::kill(int signal) {
  if (pid_ > 0) ::kill(pid_, signal);
}

ProcessResult Process::wait() {
  ProcessResult r;
  if (pid_ <= 0) return r;
  int status = 0;
  if (timeout_seconds_ > 0) {
    const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(timeout_seconds_);
    while (::waitpid(pid_, &status, WNOHANG) == 0) {
      if (std::chrono::steady_clock::now() > end) {
        ::kill(-pid_, SIGKILL);
        ::waitpid(pid_, &status, 0);
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  } else {
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
  pid_ = -1;
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  r.out = take_file(out_), r.err = take_file(err_);
  return r;
}

Process start_process(const Args& argv, const ProcessOptions& options) { return Process(argv, options); }

ProcessResult run_process(const Args& argv, const ProcessOptions& options) {
  return start_process(argv, options).wait();
}

const std::string& polywall_exe() {
  static const std::string exe = POLYWALL_EXE;
  return exe;
}

Process start_polywall(const Args& args, const ProcessOptions& options) {
  Args argv{polywall_exe()};
  argv.insert(argv.end(), args.begin(), args.end());
  return start_process(argv, options);
}

ProcessResult run_polywall(const Args& args, const ProcessOptions& options) {
  return start_polywall(args, options).wait();
}

}  // namespace polywall::testing
