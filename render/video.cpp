// VideoEncoder: frames converted to YUV 4:2:0 go to a writer thread that feeds an ffmpeg child, so
// rendering the next frame overlaps sending and encoding this one.
#include "render/video.h"

#include <fcntl.h>
#include <fmt/format.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>
#include <vector>

#include "render/render.h"
#include "render/yuv.h"
#include "store/output_file.h"

extern char** environ;

namespace polywall::render {

std::string find_program(const std::string& program) {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "");
  std::string dir;
  while (std::getline(dirs, dir, ':')) {
    std::string candidate = (dir.empty() ? "." : dir) + "/" + program;
    struct stat st {};
    if (::stat(candidate.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(candidate.c_str(), X_OK) == 0)
      return candidate;
  }
  return "";
}

namespace {

constexpr int kFfmpegNice = 5;

// The last lines ffmpeg wrote to stderr: where it says what went wrong.
std::string tail_of(std::FILE* f, size_t max_bytes = 1500) {
  if (!f) return "";
  std::fflush(f);
  long end = (std::fseek(f, 0, SEEK_END) == 0) ? std::ftell(f) : 0;
  long start = end > long(max_bytes) ? end - long(max_bytes) : 0;
  std::string s(static_cast<size_t>(end - start), '\0');
  std::fseek(f, start, SEEK_SET);
  s.resize(std::fread(s.data(), 1, s.size(), f));
  if (start > 0) {
    if (auto nl = s.find('\n'); nl != std::string::npos) s = s.substr(nl + 1);
  }
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r')) s.pop_back();
  return s.empty() ? "(ffmpeg printed nothing)" : s;
}

// "killed by signal 9" says more than "exited early" when something outside stopped ffmpeg.
std::string how_it_ended(int status) {
  if (WIFSIGNALED(status))
    return fmt::format("ffmpeg was killed by signal {} ({})", WTERMSIG(status),
                       ::strsignal(WTERMSIG(status)));
  return fmt::format("ffmpeg exited with status {}", WIFEXITED(status) ? WEXITSTATUS(status) : -1);
}

}  // namespace

struct VideoEncoder::Impl {
  std::string path;
  int width, height;
  AtomicFile output;         // ffmpeg writes its temporary file; commit() publishes it
  std::FILE* err = nullptr;  // ffmpeg's stderr, kept for the message on failure
  int sock = -1;             // our end of ffmpeg's stdin
  pid_t pid = -1;
  int frames = 0;

  std::thread writer;
  std::mutex mu;
  std::condition_variable cv;
  // Frames travel as YUV, converted on the caller's thread: the writer then always holds the next frame
  // ready when ffmpeg asks for it, and the conversion overlaps sending the frame before.
  std::optional<std::vector<std::uint8_t>> pending;  // converted, not yet taken by the writer
  std::vector<std::uint8_t> spare;                   // a buffer the writer has finished with, for reuse
  bool closing = false;
  bool write_failed = false;

  Impl(const std::string& p, int w, int h, const VideoOptions& o) : path(p), width(w), height(h), output(p) {
    if (w <= 0 || h <= 0 || w % 2 || h % 2)
      throw RenderError(fmt::format("video size {}x{} must be even in both directions (yuv420p)", w, h));
    std::string ffmpeg = find_program("ffmpeg");
    if (ffmpeg.empty()) throw RenderError("ffmpeg is not on PATH (install the ffmpeg package)");
    err = std::tmpfile();
    int fds[2];
    // A socket rather than a pipe: send(MSG_NOSIGNAL) turns a dead ffmpeg into EPIPE, not SIGPIPE.
    if (!err || ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, fds) != 0)
      throw RenderError(fmt::format("cannot start ffmpeg: {}", std::strerror(errno)));
    sock = fds[0];
    std::vector<std::string> args = {
        ffmpeg, "-hide_banner", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "yuv420p", "-color_range",
        "tv", "-colorspace", "bt709", "-s", fmt::format("{}x{}", w, h), "-framerate", std::to_string(o.fps),
        "-i", "pipe:0", "-an",
        // BT.709, tagged, as browsers assume for HD video (render/yuv.h converts with that matrix).
        "-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc", "bt709", "-c:v", "libx264",
        "-preset", o.preset, "-crf", std::to_string(o.crf), "-pix_fmt", "yuv420p", "-movflags", "+faststart",
        "-f", "mp4", "-y", output.temp_path()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t actions;
    posix_spawn_file_actions_init(&actions);
    posix_spawn_file_actions_adddup2(&actions, fds[1], 0);
    posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
    posix_spawn_file_actions_adddup2(&actions, ::fileno(err), 2);
    int rc = ::posix_spawn(&pid, ffmpeg.c_str(), &actions, nullptr, argv.data(), environ);
    posix_spawn_file_actions_destroy(&actions);
    ::close(fds[1]);
    if (rc != 0) {
      ::close(sock);
      std::fclose(err);
      throw RenderError(fmt::format("cannot start {}: {}", ffmpeg, std::strerror(rc)));
    }
    // ffmpeg's x264 threads would otherwise take CPU time evenly with the renderer that feeds them and
    // starve it; a lower priority lets the short render of each frame run at once, so the encoder is
    // never left waiting for input.
    ::setpriority(PRIO_PROCESS, pid, kFfmpegNice);
    writer = std::thread([this] { write_loop(); });
  }

  ~Impl() {
    if (pid > 0) {
      stop_writer();
      ::kill(pid, SIGTERM);
      int status = 0;
      ::waitpid(pid, &status, 0);
    }
    if (err) std::fclose(err);
  }

  void write_loop() {
    for (;;) {
      std::vector<std::uint8_t> yuv;
      {
        std::unique_lock lock(mu);
        cv.wait(lock, [this] { return pending.has_value() || closing; });
        if (!pending) return;
        yuv = std::move(*pending);
        pending.reset();
      }
      cv.notify_all();
      const std::uint8_t* p = yuv.data();
      size_t left = yuv.size();
      while (left > 0) {
        ssize_t n = ::send(sock, p, left, MSG_NOSIGNAL);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
          std::lock_guard lock(mu);
          write_failed = true;
          closing = true;
          cv.notify_all();
          return;
        }
        p += n;
        left -= size_t(n);
      }
      std::lock_guard lock(mu);
      spare = std::move(yuv);
    }
  }

  void stop_writer() {
    {
      std::lock_guard lock(mu);
      closing = true;
    }
    cv.notify_all();
    if (writer.joinable()) writer.join();
    if (sock >= 0) ::close(sock);  // ffmpeg sees the end of its input
    sock = -1;
  }

  [[noreturn]] void fail(const std::string& what) {
    stop_writer();
    int status = 0;
    ::waitpid(pid, &status, 0);
    pid = -1;
    throw RenderError(
        fmt::format("{} ({}: {}); ffmpeg said:\n{}", what, path, how_it_ended(status), tail_of(err)));
  }
};

VideoEncoder::VideoEncoder(const std::string& path, int width, int height, const VideoOptions& options)
    : impl_(std::make_unique<Impl>(path, width, height, options)) {}
VideoEncoder::~VideoEncoder() = default;
int VideoEncoder::frames() const { return impl_->frames; }

void VideoEncoder::add(const Image& frame) {
  auto& m = *impl_;
  if (m.pid <= 0) throw RenderError("the video encoder has already finished");
  if (frame.width != m.width || frame.height != m.height)
    throw RenderError(
        fmt::format("video frame is {}x{}, the video {}x{}", frame.width, frame.height, m.width, m.height));
  std::vector<std::uint8_t> yuv;
  {
    std::lock_guard lock(m.mu);
    yuv = std::move(m.spare);
  }
  rgba_to_yuv420(frame, yuv);
  {
    std::unique_lock lock(m.mu);
    m.cv.wait(lock, [&m] { return !m.pending.has_value() || m.closing; });
    if (!m.write_failed) {
      m.pending = std::move(yuv);
      ++m.frames;
    }
  }
  if (m.write_failed) m.fail("ffmpeg stopped reading frames");
  m.cv.notify_all();
}

void VideoEncoder::finish() {
  auto& m = *impl_;
  if (m.pid <= 0) throw RenderError("the video encoder has already finished");
  {
    // Let the writer drain the last frame before closing.
    std::unique_lock lock(m.mu);
    m.cv.wait(lock, [&m] { return !m.pending.has_value() || m.closing; });
  }
  if (m.write_failed) m.fail("ffmpeg stopped reading frames");
  m.stop_writer();
  int status = 0;
  ::waitpid(m.pid, &status, 0);
  m.pid = -1;
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw RenderError(fmt::format("ffmpeg failed to encode {} ({}); ffmpeg said:\n{}", m.path,
                                  how_it_ended(status), tail_of(m.err)));
  m.output.commit();
}

}  // namespace polywall::render
