#include "render/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

#include "core/atomic_file.h"

namespace liondance::render {

TemporaryOutput::TemporaryOutput(std::filesystem::path target) : target_(std::move(target)) {
  const LockedTemporary temp = create_locked_temporary(target_);
  lock_fd_ = temp.fd;
  temporary_ = temp.path;
}

TemporaryOutput::~TemporaryOutput() {
  if (!committed_) ::unlink(temporary_.c_str());
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

void TemporaryOutput::commit() {
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(lock_fd_, 0666 & ~mask);
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error("cannot rename the temporary file onto " + target_.string() + ": " +
                             std::strerror(errno));
  committed_ = true;
  ::close(lock_fd_);
  lock_fd_ = -1;
}

}  // namespace liondance::render
