// Running polywall as a user does, for the tests of its commands: one shell command, its exit code and
// everything it printed.
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace polywall::testing {

struct ShellResult {
  int code = -1;       // the exit code, or -1 when the command did not exit normally
  std::string output;  // stdout and stderr together
};

// `text` in single quotes for the shell, each ' written as '\''.
inline std::string shell_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

inline ShellResult run_shell(const std::string& command) {
  ShellResult r;
  FILE* p = ::popen((command + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (size_t n = std::fread(buf, 1, sizeof buf, p)) r.output.append(buf, n);
  const int status = ::pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace polywall::testing
