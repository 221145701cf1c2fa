#pragma once
// Runs the real `liondance` binary (LIONDANCE_BINARY) as a user would, in a temporary
// directory: fork + exec (no shell, so no quoting), stdout and stderr captured through files.

#include <fcntl.h>
#include <grp.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace liondance::cli_test {

namespace fs = std::filesystem;

class TempDir {
 public:
  TempDir() {
    std::string pattern = (fs::temp_directory_path() / "liondance_cli_test_XXXXXX").string();
    if (!mkdtemp(pattern.data())) ADD_FAILURE() << "mkdtemp failed";
    path_ = pattern;
  }
  ~TempDir() { fs::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }
  fs::path operator/(const std::string& name) const { return path_ / name; }

 private:
  fs::path path_;
};

inline std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_file(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

inline bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

struct Result {
  int code = -1;  // exit status; -1 when killed by a signal or not started
  std::string out;
  std::string err;
};

// How to run it: as this user, or as an unprivileged one (nobody) when this one is root, whom
// file permissions do not stop. The exit status kCannotDropPrivileges says that failed.
enum class As { kThisUser, kUnprivileged };
inline constexpr As kUnprivileged = As::kUnprivileged;
inline constexpr int kCannotDropPrivileges = 125;

// Starts `liondance ARGS...` in `cwd` without waiting (`program`: another copy of it); stdout
// and stderr go to cwd/.stdout and cwd/.stderr. Returns the child's pid (or -1).
inline pid_t start(const fs::path& cwd, const std::vector<std::string>& args,
                   const std::string& program = LIONDANCE_BINARY, As as = As::kThisUser) {
  const fs::path out_path = cwd / ".stdout", err_path = cwd / ".stderr";
  std::vector<std::string> argv_storage{program};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage)
    argv.push_back(a.data());
  argv.push_back(nullptr);

  pid_t pid = fork();
  if (pid == 0) {
    int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out < 0 || err < 0 || chdir(cwd.c_str()) != 0) _exit(127);
    dup2(out, STDOUT_FILENO);
    dup2(err, STDERR_FILENO);
    if (as == As::kUnprivileged && geteuid() == 0) {
      const gid_t nogroup = 65534;
      const uid_t nobody = 65534;
      if (setgroups(0, nullptr) != 0 || setgid(nogroup) != 0 || setuid(nobody) != 0)
        _exit(kCannotDropPrivileges);
    }
    execv(argv[0], argv.data());
    _exit(127);
  }
  return pid;
}

// `liondance ARGS...` with `cwd` as the working directory.
inline Result run(const fs::path& cwd, const std::vector<std::string>& args,
                  const std::string& program = LIONDANCE_BINARY, As as = As::kThisUser) {
  const fs::path out_path = cwd / ".stdout", err_path = cwd / ".stderr";
  const pid_t pid = start(cwd, args, program, as);
  Result r;
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return r;
  if (WIFEXITED(status)) r.code = WEXITSTATUS(status);
  r.out = read_file(out_path);
  r.err = read_file(err_path);
  fs::remove(out_path);
  fs::remove(err_path);
  return r;
}

inline std::string describe(const Result& r) {
  return "exit " + std::to_string(r.code) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

}  // namespace liondance::cli_test
