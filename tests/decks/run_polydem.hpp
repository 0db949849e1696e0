#pragma once
// Runs the built polydem executable (POLYDEM_EXECUTABLE) as a user would, in a scratch
// directory, and returns what it printed and how it ended. fork/exec rather than system(), so
// that a crash is seen as the signal that killed polydem, not as a shell's exit status.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace polydem_test {

struct ProcessResult {
  int exit_code = -1;  // valid when !signaled
  bool signaled = false;
  int signal = 0;
  std::string out;
  std::string err;
};

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream file(path, std::ios::binary);
  std::ostringstream text;
  text << file.rdbuf();
  return text.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);) lines.push_back(line);
  return lines;
}

// A fresh, empty directory named after the current test (one per test: a second call empties
// the same directory), in the temporary directory, where it is left.
inline std::filesystem::path scratch_directory() {
  const auto* test = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      ("polydem_deck_" + std::string(test->name()) + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// The same directory as scratch_directory(), removed with everything in it at the end of scope
// if the test has passed so far; a failed test's directory is kept (and named) so that its
// files can be looked at.
class ScratchDirectory {
public:
  ScratchDirectory() : path_(scratch_directory()) {}
  ~ScratchDirectory() {
    if (::testing::Test::HasFailure()) {
      std::fprintf(stderr, "the failed test's files are kept in %s\n", path_.c_str());
      return;
    }
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  operator const std::filesystem::path&() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

// Copies decks from the repository (paths relative to POLYDEM_SOURCE_DIR) into `dir`.
inline void copy_from_source(const std::vector<std::string>& files,
                             const std::filesystem::path& dir) {
  for (const std::string& file : files) {
    std::filesystem::path from = std::filesystem::path(POLYDEM_SOURCE_DIR) / file;
    std::filesystem::copy_file(from, dir / from.filename(),
                               std::filesystem::copy_options::overwrite_existing);
  }
}

// Runs `polydem ARGS...` in `dir` with `stdin_text` as standard input.
inline ProcessResult run_polydem(const std::vector<std::string>& args,
                                 const std::filesystem::path& dir,
                                 const std::string& stdin_text = "") {
  std::filesystem::path in = dir / ".stdin", out = dir / ".stdout", err = dir / ".stderr";
  std::ofstream(in, std::ios::binary) << stdin_text;
  std::vector<std::string> words = {POLYDEM_EXECUTABLE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);

  pid_t pid = ::fork();
  if (pid == 0) {  // the child: only async-signal-safe calls until exec
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    int in_fd = ::open(in.c_str(), O_RDONLY);
    int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in_fd < 0 || out_fd < 0 || err_fd < 0) ::_exit(126);
    ::dup2(in_fd, 0);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  ProcessResult result;
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "could not run " << POLYDEM_EXECUTABLE;
    return result;
  }
  result.signaled = WIFSIGNALED(status);
  result.signal = result.signaled ? WTERMSIG(status) : 0;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

#if POLYDEM_HAVE_MPI
// Runs `mpirun -np PROCESSES --oversubscribe polydem ARGS...` in `dir` (at most two minutes),
// allowed as root as OpenMPI requires in containers.
inline ProcessResult run_mpirun(int processes, const std::vector<std::string>& args,
                                const std::filesystem::path& dir) {
  if (std::string(POLYDEM_MPIEXEC).empty()) {
    ADD_FAILURE() << "MPI is built in but CMake found no mpiexec";
    return {};
  }
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  std::vector<std::string> words = {"timeout",
                                    "120",
                                    POLYDEM_MPIEXEC,
                                    "-np",
                                    std::to_string(processes),
                                    "--oversubscribe",
                                    POLYDEM_EXECUTABLE};
  words.insert(words.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& word : words) argv.push_back(word.data());
  argv.push_back(nullptr);
  std::filesystem::path out = dir / ".stdout", err = dir / ".stderr";
  pid_t pid = ::fork();
  if (pid == 0) {
    if (::chdir(dir.c_str()) != 0) ::_exit(126);
    int out_fd = ::open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    int err_fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (out_fd < 0 || err_fd < 0) ::_exit(126);
    ::dup2(out_fd, 1);
    ::dup2(err_fd, 2);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  ProcessResult result;
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) != pid) {
    ADD_FAILURE() << "could not run " << POLYDEM_MPIEXEC;
    return result;
  }
  result.signaled = WIFSIGNALED(status);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = read_text(out);
  result.err = read_text(err);
  return result;
}

#endif

}  // namespace polydem_test
