#include "core/atomic_file.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace liondance {

namespace {

[[noreturn]] void fail(const std::string& what, const std::filesystem::path& path, int err) {
  throw std::runtime_error(what + " " + path.string() + ": " + std::strerror(err));
}

constexpr std::string_view kTemporaryMark = ".tmp.";
constexpr std::size_t kUniqueChars = 6;  // mkstemp's XXXXXX

bool same_file(int fd, const std::filesystem::path& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::stat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev &&
         a.st_ino == b.st_ino;
}

}  // namespace

LockedTemporary create_locked_temporary(const std::filesystem::path& target) {
  // The temporary lives in the target's directory so the rename never crosses filesystems.
  std::filesystem::path dir = target.parent_path();
  if (dir.empty()) dir = ".";
  const std::string name = "." + target.filename().string() + std::string(kTemporaryMark) +
                           std::string(kUniqueChars, 'X');
  for (;;) {
    std::string pattern = (dir / name).string();
    const int fd = ::mkstemp(pattern.data());
    if (fd < 0) fail("cannot create a temporary file for", target, errno);
    if (::flock(fd, LOCK_EX) != 0) {
      const int err = errno;
      ::close(fd);
      ::unlink(pattern.c_str());
      fail("cannot lock a temporary file for", target, err);
    }
    // A cleaner may have taken it for a leftover between mkstemp and flock: then start again.
    if (same_file(fd, pattern)) return {fd, pattern};
    ::close(fd);
  }
}

void write_file_atomically(const std::filesystem::path& path, std::string_view contents) {
  const LockedTemporary temp = create_locked_temporary(path);
  const int fd = temp.fd;
  const std::string& pattern = temp.path.native();

  const char* p = contents.data();
  std::size_t left = contents.size();
  while (left > 0) {
    ssize_t n = ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      int err = errno;
      ::unlink(pattern.c_str());
      ::close(fd);
      fail("cannot write", path, err);
    }
    p += n;
    left -= std::size_t(n);
  }
  // mkstemp creates 0600; outputs should be readable like any file the user makes.
  mode_t mask = ::umask(0);
  ::umask(mask);
  ::fchmod(fd, 0666 & ~mask);
  if (::fsync(fd) != 0) {
    int err = errno;
    ::unlink(pattern.c_str());
    ::close(fd);
    fail("cannot flush", path, err);
  }
  // Renamed while still locked: no cleaner sees an unlocked temporary that is about to be used.
  if (::rename(pattern.c_str(), path.c_str()) != 0) {
    int err = errno;
    ::unlink(pattern.c_str());
    ::close(fd);
    fail("cannot rename the temporary file onto", path, err);
  }
  if (::close(fd) != 0) fail("cannot flush", path, errno);
}

bool is_temporary_name(const std::string& file_name) {
  std::string_view n = file_name;
  if (n.size() > 4 && n.substr(n.size() - 4) == ".exr") n.remove_suffix(4);
  const std::size_t tail = kTemporaryMark.size() + kUniqueChars;
  if (n.size() < 2 + tail || n[0] != '.') return false;
  if (n.substr(n.size() - tail, kTemporaryMark.size()) != kTemporaryMark) return false;
  for (char c : n.substr(n.size() - kUniqueChars)) {
    const bool alnum = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9');
    if (!alnum) return false;
  }
  return true;
}

std::vector<std::filesystem::path> remove_stale_temporaries(
    const std::filesystem::path& dir, std::filesystem::file_time_type before) {
  std::vector<std::filesystem::path> removed;
  std::error_code ec;
  for (const std::filesystem::directory_entry& e : std::filesystem::directory_iterator(dir, ec)) {
    if (!is_temporary_name(e.path().filename().string()) || !e.is_regular_file(ec)) continue;
    if (e.last_write_time(ec) >= before || ec) continue;
    const int fd = ::open(e.path().c_str(), O_RDWR | O_CLOEXEC | O_NOFOLLOW);
    if (fd < 0) continue;
    // A writer holds its temporary locked until the rename: a lock we get means none does.
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0 && same_file(fd, e.path()) &&
        ::unlink(e.path().c_str()) == 0)
      removed.push_back(e.path());
    ::close(fd);
  }
  return removed;
}

std::string unwritable_folder_problem(const std::filesystem::path& dir) {
  std::string pattern = (dir / ".liondance-write-test.XXXXXX").string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) return std::strerror(errno);
  ::close(fd);
  ::unlink(pattern.c_str());
  return "";
}

std::string output_folder_problem(const std::filesystem::path& dir, const std::string& remedy) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create the output folder " + dir.string() + " (" + ec.message() + ")";
  if (const std::string problem = unwritable_folder_problem(dir); !problem.empty())
    return "cannot write into the output folder " + dir.string() + " (" + problem +
           "): make it writable, or " + remedy;
  return "";
}

}  // namespace liondance
