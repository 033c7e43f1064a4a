// A folder for a fuzz target's files, one per fuzzing process, in memory where the system has /dev/shm,
// removed at exit. libFuzzer ends its runs with _Exit, which skips the removal, so each new folder also
// removes those of processes that no longer exist.
#pragma once

#include <signal.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <string>

struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    const std::string prefix = "polywall-fuzz-" + name + "-";
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(base, ec)) {
      const std::string f = e.path().filename().string();
      if (f.rfind(prefix, 0) != 0 || f.size() == prefix.size() || f.size() > prefix.size() + 9) continue;
      const std::string pid = f.substr(prefix.size());
      if (pid.find_first_not_of("0123456789") == std::string::npos && ::kill(std::stoi(pid), 0) != 0 &&
          errno == ESRCH)
        fs::remove_all(e.path(), ec);
    }
    path = base / (prefix + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};
