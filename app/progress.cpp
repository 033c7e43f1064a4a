#include "app/progress.h"

#include <unistd.h>

#include <cstdio>

#include <fmt/format.h>

namespace polywall::app {

Progress::Progress(std::string label, bool enabled)
    : label_(std::move(label)), enabled_(enabled), start_(std::chrono::steady_clock::now()) {}

Progress::~Progress() { finish(); }

bool Progress::stderr_is_terminal() { return ::isatty(STDERR_FILENO) == 1; }

void Progress::update(const std::string& part, long long done, long long total) {
  if (!enabled_) return;
  std::lock_guard lock(mu_);
  parts_[part] = {done, total};
  auto now = std::chrono::steady_clock::now();
  // Redraw at most ten times a second: the bar must not cost the work it reports.
  if (done < total && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw();
}

void Progress::note(std::string text) {
  if (!enabled_) return;
  std::lock_guard lock(mu_);
  note_ = std::move(text);
}

void Progress::draw() {
  long long done = 0, total = 0;
  for (const auto& [_, p] : parts_) done += p.first, total += p.second;
  double frac = total > 0 ? static_cast<double>(done) / total : 0;
  double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  double rate = secs > 0 ? done / secs : 0;
  double eta = rate > 0 ? (total - done) / rate : 0;
  constexpr int kWidth = 30;
  int filled = static_cast<int>(frac * kWidth);
  std::string bar(filled, '#');
  bar.resize(kWidth, '.');
  fmt::print(stderr, "\r{} [{}] {:3.0f}%  {:.0f}/s  ETA {:.0f}s{}{}   ", label_, bar, 100 * frac, rate, eta,
             note_.empty() ? "" : "  ", note_);
  std::fflush(stderr);
  drawn_ = true;
}

void Progress::finish() {
  if (!enabled_ || !drawn_) return;
  std::lock_guard lock(mu_);
  fmt::print(stderr, "\r{:80}\r", "");
  std::fflush(stderr);
  drawn_ = false;
}

}  // namespace polywall::app
