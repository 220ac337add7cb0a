// A file written whole or not at all: written under a temporary name beside it, then renamed
// into place, so that a reader (or a run killed half-way) never sees half a file. Every writer
// of a result file goes through it: the text files, the pictures, the HDF5 files, the tables.
#pragma once
#include <string>

namespace gbdvib {

class AtomicFile {
 public:
  // `what` names the file in errors ("the checkpoint"); the temporary file is path + tmp_suffix
  // (".tmp": run_folder.cpp knows it as a killed write's leftover).
  AtomicFile(std::string path, std::string what, std::string tmp_suffix = ".tmp");
  // Removes the temporary file unless commit() has moved it: a failed write leaves nothing.
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Where the writer writes (closed before commit()).
  const std::string& tmp() const { return tmp_; }
  const std::string& path() const { return path_; }

  // Renames the temporary file into place. `durable`: fsync it first, so that what replaces the
  // previous file is on disk (a checkpoint: after a crash, the old one or the whole new one).
  // Throws std::runtime_error naming the file.
  void commit(bool durable = false);

 private:
  std::string path_, what_, tmp_;
  bool done_ = false;
};

}  // namespace gbdvib
