#include "util/log.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "util/error.hpp"
#include "util/special_files.hpp"

namespace polydem {

Log::Log() = default;
Log::~Log() {
  end_progress();
  std::cout.flush();
  if (file_) file_->flush();  // never throws: a failure was reported when it happened
}

void Log::open_file(const std::string& path, bool append) {
  close_file();
  if (path == "none") return;
  refuse_blocking_output(path, "log file");
  // A missing folder is created, as every other writer does (dump, restart, thermo table).
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  std::error_code ignored;  // a failure shows as the open's error below
  if (!parent.empty()) std::filesystem::create_directories(parent, ignored);
  errno = 0;
  auto file = std::make_unique<std::ofstream>(path, append ? std::ios::app : std::ios::trunc);
  if (!*file)
    throw Error("cannot open log file '" + path + "'" +
                (errno != 0 ? ": " + std::string(std::strerror(errno)) : std::string()));
  file_ = std::move(file);
  path_ = path;
}

void Log::close_file() {
  if (file_) {
    file_->flush();
    check_file();
  }
  file_.reset();
  path_.clear();
}

void Log::check_file() {
  if (!file_ || *file_) return;
  const int error = errno;
  const std::string path = path_;
  file_.reset();
  path_.clear();
  throw Error("cannot write log file '" + path + "'" +
              (error != 0 ? ": " + std::string(std::strerror(error)) : ": disk full?"));
}

void Log::end_progress() {
  if (progress_open_) {
    std::cout << "\r\033[K";
    progress_open_ = false;
  }
}

void Log::line(const std::string& text) {
  screen_line(text);
  file_line(text);
}

void Log::screen_line(const std::string& text) {
  if (capture_) capture_->append(text).push_back('\n');
  if (!screen_) return;
  end_progress();
  std::cout << text << '\n';
}

void Log::file_line(const std::string& text) {
  if (!file_) return;
  errno = 0;
  *file_ << text << '\n';
  check_file();
}

void Log::warning(const std::string& text) { line("WARNING: " + text); }

void Log::progress(const std::string& text) {
  if (!screen_) return;
  // On a terminal the line is rewritten in place; into a file or pipe it is a plain line.
  static const bool terminal = isatty(STDOUT_FILENO) == 1;
  if (!terminal) {
    std::cout << text << '\n' << std::flush;
    return;
  }
  std::cout << '\r' << text << "\033[K" << std::flush;
  progress_open_ = true;
}

void Log::flush() {
  end_progress();
  std::cout.flush();
  if (!file_) return;
  errno = 0;
  file_->flush();
  check_file();
}

}  // namespace polydem
