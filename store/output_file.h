// Files that appear whole or not at all: written under a temporary name, then renamed.
// Every output of polywall goes through here, so an interrupted run never leaves a file that looks finished.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "scenario/error.h"

namespace polywall {

// An output that can't be written names its path. Where the place itself refuses (a folder that can't be
// created or written, a file that can't be opened) it is an InputError: the user can fix it by choosing
// another folder (exit 2). A write that fails midway, e.g. on a full disk, is a RuntimeError (exit 1).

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

// Writes `bytes` to `path` atomically.
void write_file_atomic(const std::string& path, std::string_view bytes);

// Creates `dir` and its parents; an InputError naming it when that fails or it is not writable.
void ensure_directory(const std::string& dir);

}  // namespace polywall
