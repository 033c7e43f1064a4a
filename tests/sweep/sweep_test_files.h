// Sweep and scenario files written into a test's own folder.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/common/files.h"

namespace polywall::testing {

// Writes `text` to dir/name (creating dir) and returns the path.
inline std::string write_text(const std::filesystem::path& dir, const std::string& name,
                              const std::string& text) {
  std::filesystem::create_directories(dir);
  const std::filesystem::path p = dir / name;
  std::ofstream(p, std::ios::binary) << text;
  return p.string();
}

// The tests' small scenario (tests/sweep/tiny.json), copied beside the sweep files that name it.
inline std::string copy_tiny(const std::filesystem::path& dir) {
  return write_text(dir, "tiny.json", read_file(std::string(POLYWALL_SWEEP_TEST_DIR) + "/tiny.json"));
}

}  // namespace polywall::testing
