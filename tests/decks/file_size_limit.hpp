#pragma once
// Runs polydem as run_polydem() does, with a limit on the size of every file it writes
// (RLIMIT_FSIZE, as `ulimit -f`): a write beyond it fails with EFBIG as on a full disk, for
// root and non-root alike (SIGXFSZ, which would kill the process instead, is ignored, as a
// shell with `trap '' XFSZ` does). Standard output and error are pipes, so the limit does not
// touch them.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <vector>

#include "run_polydem.hpp"

namespace polydem_test {

namespace detail {
inline std::string drain(int fd) {
  std::string text;
  char buffer[4096];
  for (ssize_t got; (got = ::read(fd, buffer, sizeof buffer)) > 0;)
    text.append(buffer, static_cast<std::size_t>(got));
  ::close(fd);
  return text;
}
}  // namespace detail

inline ProcessResult run_polydem_with_file_limit(const std::vector<std::string>& args,
                                                 const std::filesystem::path& dir,
                                                 rlim_t max_file_bytes) {
  std::vector<std::string> words = {POLYDEM_EXECUTABLE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  int out[2], err[2];
  ProcessResult result;
  if (::pipe(out) != 0 || ::pipe(err) != 0) {
    ADD_FAILURE() << "pipe failed";
    return result;
  }
  const pid_t pid = ::fork();
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    const struct rlimit limit = {max_file_bytes, max_file_bytes};
    if (::chdir(dir.c_str()) != 0 || ::setrlimit(RLIMIT_FSIZE, &limit) != 0) ::_exit(126);
    ::signal(SIGXFSZ, SIG_IGN);  // kept across exec
    const int in = ::open("/dev/null", O_RDONLY);
    ::dup2(in, 0);
    ::dup2(out[1], 1);
    ::dup2(err[1], 2);
    ::close(out[0]);
    ::close(err[0]);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  // Short outputs: reading one pipe to its end before the other cannot block the child.
  result.out = detail::drain(out[0]);
  result.err = detail::drain(err[0]);
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "could not run " << POLYDEM_EXECUTABLE;
    return result;
  }
  result.signaled = WIFSIGNALED(status);
  result.signal = result.signaled ? WTERMSIG(status) : 0;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

}  // namespace polydem_test
