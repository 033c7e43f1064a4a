#include "render/data_dir.h"

#include <dlfcn.h>
#include <fmt/format.h>
#include <link.h>

#include "render/render.h"

namespace polywall::render {

namespace fs = std::filesystem;

namespace {

// The file this code was loaded from. For the main executable the link map's name is empty (and dladdr's
// is argv[0], which may be relative), so /proc/self/exe names it instead.
fs::path loaded_binary() {
  Dl_info info{};
  link_map* map = nullptr;
  if (dladdr1(reinterpret_cast<void*>(&loaded_binary), &info, reinterpret_cast<void**>(&map),
              RTLD_DL_LINKMAP) &&
      map && map->l_name && map->l_name[0])
    return fs::weakly_canonical(map->l_name);
  return fs::read_symlink("/proc/self/exe");
}

fs::path find_data_dir() {
  const fs::path binary = loaded_binary();
  for (fs::path dir = binary.parent_path(); !dir.empty(); dir = dir.parent_path()) {
    const fs::path candidate = dir / "share" / "polywall";
    std::error_code ec;
    if (fs::is_regular_file(candidate / "fonts.conf", ec)) return candidate;
    if (dir == dir.root_path()) break;
  }
  throw RenderError(
      fmt::format("no share/polywall/fonts.conf above {}; polywall is not installed completely "
                  "(reinstall it, or run the one in the build folder)",
                  binary.string()));
}

}  // namespace

const fs::path& data_dir() {
  static const fs::path dir = find_data_dir();  // thread-safe; a failure throws again on the next call
  return dir;
}

}  // namespace polywall::render
