// A folder for a fuzz target's files, one per fuzzing process, in memory where the system has /dev/shm,
// removed at exit.
#pragma once

#include <unistd.h>

#include <filesystem>
#include <string>

struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(const std::string& name) {
    namespace fs = std::filesystem;
    const fs::path base = fs::exists("/dev/shm") ? fs::path("/dev/shm") : fs::temp_directory_path();
    path = base / ("polywall-fuzz-" + name + "-" + std::to_string(::getpid()));
    fs::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
};
