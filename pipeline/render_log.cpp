#include "pipeline/render_log.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace liondance::pipeline {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int err) {
  throw RenderLogError(what + " the log " + path.string() + ": " + std::strerror(err));
}

}  // namespace

RenderLog::RenderLog(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0666);
  if (fd_ < 0) fail("cannot open", path, errno);
  // A half line from a run that died mid-write: end it, so that the next line starts fresh.
  struct stat st {};
  if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
    const int in = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    char last = '\n';
    if (in >= 0) {
      if (::pread(in, &last, 1, st.st_size - 1) != 1) last = '\n';
      ::close(in);
    }
    if (last != '\n') {
      try {
        write_all("\n");
      } catch (...) {
        ::close(fd_);
        throw;
      }
    }
  }
}

RenderLog::~RenderLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RenderLog::write_line(const std::string& line) {
  write_all(line + "\n");
}

void RenderLog::write_all(const std::string& text) {
  const char* p = text.data();
  std::size_t left = text.size();
  while (left > 0) {
    const ssize_t n = ::write(fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail("cannot write to", path_, errno);
    if (n == 0) fail("cannot write to", path_, ENOSPC);
    p += n;
    left -= std::size_t(n);
  }
}

}  // namespace liondance::pipeline
