#pragma once
// Text output of a run: the screen and the log file, as in LAMMPS. Every layer that has
// something to tell the user (warnings, thermo rows, progress) writes here; nothing prints
// to std::cout directly.
#include <fstream>
#include <memory>
#include <string>

namespace polydem {

class Log {
public:
  Log();
  ~Log();
  Log(const Log&) = delete;
  Log& operator=(const Log&) = delete;

  // Open (truncate) a log file; "none" closes it. Throws polydem::Error if it cannot be opened.
  void open_file(const std::string& path, bool append = false);
  void close_file();
  void set_screen(bool on) { screen_ = on; }
  bool screen() const { return screen_; }
  bool has_file() const { return file_ != nullptr; }
  const std::string& file_path() const { return path_; }  // empty without a log file

  // A line to both screen and log (a newline is added).
  void line(const std::string& text);
  // Only to the screen / only to the log file.
  void screen_line(const std::string& text);
  void file_line(const std::string& text);
  // "WARNING: text" to both.
  void warning(const std::string& text);
  // A transient progress line on the screen only (overwritten by the next one).
  void progress(const std::string& text);
  // Screen and log file written out now (a thermo row can be followed with `tail -f`).
  void flush();

  // A write to the log file that fails (a full disk) throws polydem::Error naming the file,
  // once: the file is then closed, so that reporting the error cannot fail again.

  // Tests: also append every line() / screen_line() text (with '\n') to *buffer; null stops it.
  void set_capture(std::string* buffer) { capture_ = buffer; }

private:
  void end_progress();
  void check_file();
  bool screen_ = true;
  bool progress_open_ = false;
  std::string* capture_ = nullptr;
  std::unique_ptr<std::ofstream> file_;
  std::string path_;
};

}  // namespace polydem
