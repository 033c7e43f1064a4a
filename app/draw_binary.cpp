#include "app/draw_binary.h"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "scenario/error.h"

namespace polywall::app {

namespace fs = std::filesystem;

void exec_draw_binary(char** argv) {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  if (ec)
    throw RuntimeError(fmt::format("cannot find this polywall binary (/proc/self/exe): {}", ec.message()));
  const fs::path beside = self.parent_path() / "polywall-draw";
  const fs::path installed = self.parent_path().parent_path() / "lib" / "polywall" / "polywall-draw";
  std::string tried;
  for (const fs::path& p : {beside, installed}) {
    ::execv(p.c_str(), argv);  // returns only when it failed
    tried += fmt::format("{}{} ({})", tried.empty() ? "" : ", ", p.string(), std::strerror(errno));
  }
  throw RuntimeError(
      fmt::format("cannot start polywall-draw, which draws for polywall: tried {}; polywall is "
                  "not installed completely (reinstall it, or run the one in the build folder)",
                  tried));
}

}  // namespace polywall::app
