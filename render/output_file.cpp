#include "render/output_file.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

namespace liondance::render {

TemporaryOutput::TemporaryOutput(std::filesystem::path target) : target_(std::move(target)) {
  std::filesystem::path dir = target_.parent_path();
  if (dir.empty()) dir = ".";
  std::string extension = target_.extension().string();
  std::string pattern =
      (dir / ("." + target_.filename().string() + ".tmp.XXXXXX" + extension)).string();
  int fd = ::mkstemps(pattern.data(), int(extension.size()));
  if (fd < 0)
    throw std::runtime_error("cannot create a temporary file for " + target_.string() + ": " +
                             std::strerror(errno));
  ::close(fd);
  temporary_ = pattern;
}

TemporaryOutput::~TemporaryOutput() {
  if (!committed_) ::unlink(temporary_.c_str());
}

void TemporaryOutput::commit() {
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::chmod(temporary_.c_str(), 0666 & ~mask);
  if (::rename(temporary_.c_str(), target_.c_str()) != 0)
    throw std::runtime_error("cannot rename the temporary file onto " + target_.string() + ": " +
                             std::strerror(errno));
  committed_ = true;
}

}  // namespace liondance::render
