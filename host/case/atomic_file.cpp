#include "host/case/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <stdexcept>
#include <utility>

namespace gbdvib {

AtomicFile::AtomicFile(std::string path, std::string what, std::string tmp_suffix)
    : path_(std::move(path)), what_(std::move(what)), tmp_(path_ + tmp_suffix) {}

AtomicFile::~AtomicFile() {
  if (!done_) std::remove(tmp_.c_str());
}

void AtomicFile::commit(bool durable) {
  if (durable) {
    const int fd = ::open(tmp_.c_str(), O_RDONLY);
    if (fd < 0 || ::fsync(fd) != 0) {
      if (fd >= 0) ::close(fd);
      throw std::runtime_error(tmp_ + ": cannot flush " + what_ + " to disk");
    }
    ::close(fd);
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0)
    throw std::runtime_error(path_ + ": cannot move " + what_ + " into place");
  done_ = true;
}

}  // namespace gbdvib
