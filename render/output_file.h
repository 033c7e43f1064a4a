// Files that appear whole or not at all: written under a temporary name, then renamed.
// Every output of polywall goes through here, so an interrupted run never leaves a file that looks finished.
#pragma once

#include <cstdio>
#include <stdexcept>
#include <string>
#include <string_view>

namespace polywall {

// An output that can't be written. what() names the path. `in_the_way()` is true when the place itself
// refuses (a folder that can't be created or written, a file that can't be opened): the user can fix
// that by choosing another folder (exit 2). Otherwise the write failed midway, e.g. a full disk (exit 1).
class OutputError : public std::runtime_error {
 public:
  OutputError(const std::string& what, bool in_the_way) : std::runtime_error(what), in_the_way_(in_the_way) {}
  bool in_the_way() const { return in_the_way_; }

 private:
  bool in_the_way_;
};

// Opens "<path>.tmp-<pid>"; commit() flushes, closes and renames it to `path`.
// Destroyed without commit(), it removes the temporary file.
class AtomicFile {
 public:
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  void write(const void* data, size_t bytes);
  void write(std::string_view text) { write(text.data(), text.size()); }
  std::FILE* handle() { return file_; }  // for libraries that write to a FILE*
  const std::string& temp_path() const { return temp_; }
  void commit();

 private:
  std::string path_, temp_;
  std::FILE* file_ = nullptr;
};

// Writes `bytes` to `path` atomically. Throws OutputError.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Creates `dir` and its parents; throws OutputError naming it when that fails or it is not writable.
void ensure_directory(const std::string& dir);

}  // namespace polywall
