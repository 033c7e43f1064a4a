// A report opened in real headless Chromium, as a reader opens it: a copy of the page with a probe that
// records every load and console error and, once everything has loaded, each image's decoded width and
// each video's duration. Shared by the command tests of every report section.
#pragma once

#include <unistd.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "tests/common/files.h"
#include "tests/common/process.h"

namespace polywall::testing {

// A fresh Chromium profile in /tmp, removed when the test is done with it.
struct TempProfile {
  std::filesystem::path dir;
  TempProfile() {
    char templ[] = "/tmp/polywall-chromium-XXXXXX";
    dir = mkdtemp(templ) ? std::filesystem::path(templ)
                         : std::filesystem::temp_directory_path() / "polywall-chromium";
  }
  ~TempProfile() {
    std::error_code ec;
    std::filesystem::remove_all(dir, ec);
  }
};

// Chromium with `args` after the flags every run needs, killed if it takes over two minutes.
inline ProcessResult run_chromium(const Args& args) {
  const TempProfile profile;
  Args argv = {"chromium",
               "--headless",
               "--no-sandbox",
               "--disable-gpu",
               "--disable-background-networking",
               "--no-first-run",
               "--hide-scrollbars",
               "--user-data-dir=" + profile.dir.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv, {.timeout_seconds = 120});
}

// Collects load errors and console errors from the first moment, and once everything (video metadata
// included) has loaded, writes what it found into the DOM for --dump-dom to carry out.
inline constexpr const char* kProbeHead = R"(<script>
window.__pw = {errors: []};
window.addEventListener('error', function (e) {
  __pw.errors.push('error: ' + (e.message || (e.target && (e.target.src || e.target.currentSrc)) || 'unknown'));
}, true);
(function () { var orig = console.error; console.error = function () {
  __pw.errors.push('console.error: ' + Array.prototype.join.call(arguments, ' ')); orig.apply(console, arguments); }; })();
</script>
)";
inline constexpr const char* kProbeTail = R"(<script>
window.addEventListener('load', function () {
  var vids = Array.prototype.slice.call(document.querySelectorAll('video'));
  Promise.all(vids.map(function (v) {
    return v.readyState >= 1 ? null : new Promise(function (r) {
      v.addEventListener('loadedmetadata', r); v.addEventListener('error', r); });
  })).then(function () {
    var imgs = Array.prototype.slice.call(document.images);
    var out = {
      title: document.title,
      images: imgs.map(function (i) { return {src: i.getAttribute('src').slice(0, 60), w: i.naturalWidth}; }),
      videos: vids.map(function (v) { return {duration: v.duration, error: v.error ? v.error.code : 0}; }),
      errors: __pw.errors,
      description: (document.querySelector('.description') || {}).textContent || ''
    };
    var pre = document.createElement('pre');
    pre.id = 'pw-probe';
    pre.textContent = JSON.stringify(out);
    document.body.appendChild(pre);
  });
});
</script>
)";

struct ChromiumProbe {
  std::string failure;    // why there is no report ("" when there is one)
  nlohmann::json report;  // title, images [{src, w}], videos [{duration, error}], errors, description
};

// Writes probe.html beside `index` (the page itself stays as shipped), loads it, and reads the probe's
// report out of the dumped DOM; Chromium's output goes to `work`/chromium.log.
inline ChromiumProbe probe_in_chromium(const std::filesystem::path& index,
                                       const std::filesystem::path& work) {
  ChromiumProbe out;
  std::string probe = read_file(index);
  if (probe.empty()) return out.failure = index.string() + " is empty or missing", out;
  probe.insert(probe.find("<head>") + 6, kProbeHead);
  probe.insert(probe.rfind("</body>"), kProbeTail);
  const std::filesystem::path page = index.parent_path() / "probe.html";
  std::ofstream(page) << probe;
  // Virtual time lets Chromium run the page's timers and loads to the end before dumping the DOM.
  const ProcessResult r =
      run_chromium({"--virtual-time-budget=15000", "--dump-dom", "file://" + page.string()});
  std::ofstream(work / "chromium.log") << r.err;
  if (r.code == 127) return out.failure = r.err + "(make deps installs chromium)", out;
  if (r.code != 0) return out.failure = "chromium failed:\n" + r.err, out;
  const std::string& dumped = r.out;
  const std::string open = "<pre id=\"pw-probe\">", close = "</pre>";
  const size_t a = dumped.find(open);
  if (a == std::string::npos)
    return out.failure = "the probe never reported; DOM: " + dumped.substr(0, 2000), out;
  const size_t b = dumped.find(close, a);
  std::string text = dumped.substr(a + open.size(), b - a - open.size());
  // The DOM dump escapes the JSON's text; undo the escapes it uses.
  for (auto [from, to] :
       {std::pair{"&quot;", "\""}, std::pair{"&lt;", "<"}, std::pair{"&gt;", ">"}, std::pair{"&amp;", "&"}}) {
    for (size_t p = text.find(from); p != std::string::npos; p = text.find(from, p + 1))
      text.replace(p, std::strlen(from), to);
  }
  out.report = nlohmann::json::parse(text);
  return out;
}

// A `width` x `height` screenshot of `index` into `shot`; Chromium's exit code (its output goes to `log`).
inline int chromium_screenshot(const std::filesystem::path& index, const std::filesystem::path& shot,
                               const std::filesystem::path& log, int width = 1400, int height = 2000) {
  const ProcessResult r = run_chromium(
      {"--screenshot=" + shot.string(),
       "--window-size=" + std::to_string(width) + "," + std::to_string(height), "file://" + index.string()});
  std::ofstream(log) << r.output();
  return r.code;
}

}  // namespace polywall::testing
