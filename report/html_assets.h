// The report's files under DIR/assets/, and how the page refers to them: a relative path, or with
// --self-contained a base64 data: URL. The files are written either way (assets/ is the full set of
// figures, for reuse); the video is only ever referred to as a file.
#pragma once

#include <string>
#include <string_view>

#include "report/html_page.h"
#include "store/output_path.h"

namespace polywall::report {

class AssetStore {
 public:
  // Creates DIR/assets/. Throws InputError when it cannot.
  AssetStore(std::string out_dir, bool inline_images);

  // Writes `bytes` to DIR/assets/`name` atomically and returns what an <img src> should hold.
  std::string add(const std::string& name, std::string_view bytes, const char* mime);
  // For a file some other writer has already put at path(name): the src that shows it.
  std::string src_of_written(const std::string& name, const char* mime);

  // DIR/assets/`name`, checked to stay inside DIR/assets (store/output_path.h).
  std::string path(const std::string& name) const { return path_inside(dir_ + "/assets", name); }
  static std::string href(const std::string& name) { return "assets/" + name; }
  bool inline_images() const { return inline_; }
  double write_seconds() const { return write_seconds_; }  // time spent writing asset files

 private:
  std::string dir_;
  bool inline_;
  double write_seconds_ = 0;
};

// Writes a figure drawn as `png` (2x) and `svg` under assets/ as NAME.png and NAME.svg, and returns the
// Figure showing it at `width` x `height` CSS px; the caller adds alt text and caption. A self-contained
// page links to no SVG (they stay in assets/), as it must work as a lone file.
Figure add_figure(AssetStore& store, const std::string& name, std::string_view png, std::string_view svg,
                  double width, double height);

// A file name made of [A-Za-z0-9._-] from any scenario name, so a hostile name can't leave DIR/assets/.
std::string safe_file_name(const std::string& name);

}  // namespace polywall::report
