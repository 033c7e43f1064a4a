// polywall's one error model. Every layer throws an Error of one of two kinds, and main() alone turns
// it into the exit code (exit_code()):
//   - InputError: bad input or usage, which the user can fix (a malformed or out-of-range file, an
//     unknown option, an unreadable or truncated file, a missing ffmpeg, an unwritable output folder);
//   - RuntimeError: the work itself failed (a renderer, ffmpeg, a full disk, a run that diverged).
// Narrower types derive from these two where a caller must tell them apart (ScenarioError,
// SimulationError, RenderError). Messages name what and where; main prints them as they are.
#pragma once

#include <exception>
#include <stdexcept>
#include <string>

namespace polywall {

// Exit codes of every polywall command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRuntime = 1;  // the work itself failed
inline constexpr int kExitInput = 2;    // bad usage or bad input: the user can fix it

enum class ErrorKind { input, runtime };

class Error : public std::runtime_error {
 public:
  Error(ErrorKind kind, const std::string& what) : std::runtime_error(what), kind_(kind) {}
  ErrorKind kind() const { return kind_; }

 private:
  ErrorKind kind_;
};

class InputError : public Error {
 public:
  explicit InputError(const std::string& what) : Error(ErrorKind::input, what) {}
};

class RuntimeError : public Error {
 public:
  explicit RuntimeError(const std::string& what) : Error(ErrorKind::runtime, what) {}
};

// kExitInput for an InputError, kExitRuntime for any other exception (a RuntimeError, and whatever a
// library threw: std::bad_alloc, a std::system_error from a thread).
int exit_code(const std::exception& e);

}  // namespace polywall
