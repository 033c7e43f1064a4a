#include "store/output_path.h"

#include <fmt/format.h>

#include <filesystem>

#include "scenario/error.h"

namespace polywall {

namespace fs = std::filesystem;

namespace {

// Component by component, so that "out2" is not taken for a folder inside "out".
bool strictly_under(const fs::path& path, const fs::path& folder) {
  const fs::path rel = path.lexically_relative(folder);
  return !rel.empty() && rel != "." && *rel.begin() != "..";
}

}  // namespace

std::string path_inside(const std::string& folder, const std::string& relative) {
  const fs::path rel(relative), joined = fs::path(folder) / rel;
  std::error_code ec_folder, ec_path;
  // weakly_canonical resolves what exists (links included) and normalises the rest lexically.
  const fs::path base = fs::weakly_canonical(fs::absolute(folder), ec_folder);
  const fs::path full = fs::weakly_canonical(fs::absolute(joined), ec_path);
  const bool inside =
      !rel.empty() && !rel.is_absolute() && !ec_folder && !ec_path && strictly_under(full, base);
  if (!inside)
    throw InputError(fmt::format("{}: lies outside the output folder {}; refusing to write there",
                                 joined.string(), folder));
  return joined.string();
}

}  // namespace polywall
