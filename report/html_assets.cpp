#include "report/html_assets.h"

#include <chrono>
#include <fstream>
#include <sstream>

#include "render/output_file.h"
#include "report/html_text.h"

namespace polywall::report {

AssetStore::AssetStore(std::string out_dir, bool inline_images)
    : dir_(std::move(out_dir)), inline_(inline_images) {
  ensure_directory(dir_ + "/assets");
}

std::string AssetStore::add(const std::string& name, std::string_view bytes, const char* mime) {
  const auto t0 = std::chrono::steady_clock::now();
  write_file_atomic(path(name), bytes);
  write_seconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (inline_) return std::string("data:") + mime + ";base64," + base64(bytes);
  return href(name);
}

std::string AssetStore::src_of_written(const std::string& name, const char* mime) {
  if (!inline_) return href(name);
  std::ifstream in(path(name), std::ios::binary);
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (!in) throw RuntimeError(path(name) + ": cannot read back for inlining");
  return std::string("data:") + mime + ";base64," + base64(bytes.str());
}

std::string safe_file_name(const std::string& name) {
  std::string out;
  for (char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '-' ||
                    c == '_' || (c == '.' && !out.empty());
    out += ok ? c : '_';
  }
  return out.empty() ? "scenario" : out;
}

}  // namespace polywall::report
