#include "io/thermo_table.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <sstream>

#include "io/files.hpp"
#include "io/thermo_format.hpp"
#include "util/error.hpp"
#include "util/special_files.hpp"

namespace polydem {

namespace {

constexpr const char* kStageColumn = "stage";

CellFormat table_format(const std::string& keyword) {
  if (keyword == "step") return CellFormat::parse("%10d");
  return CellFormat::parse(is_integer_keyword(keyword) ? "%12d" : "%16.10g");
}

// The name right-aligned to the width of the column's numbers, so that the header sits above
// them; one blank between columns.
void append_cell(std::string& line, const std::string& text, int width) {
  if (!line.empty()) line += ' ';
  if (static_cast<int>(text.size()) < width) line.append(width - text.size(), ' ');
  line += text;
}

}  // namespace

ThermoTable::ThermoTable(std::string path) : path_(std::move(path)) {
  refuse_blocking_output(path_, "thermo table");
  ensure_parent_directory(path_);
  errno = 0;
  out_.open(path_, std::ios::trunc);
  if (!out_)
    throw Error("cannot open thermo table '" + path_ + "'" +
                (errno != 0 ? ": " + std::string(std::strerror(errno)) : std::string()));
}

namespace {

std::vector<std::string> words_of(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

ThermoTable::ThermoTable(std::string path, long step, Continued) : path_(std::move(path)) {
  refuse_blocking_output(path_, "thermo table");
  std::string text;
  {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw Error("cannot continue thermo table '" + path_ + "': cannot read it");
    std::ostringstream all;
    all << in.rdbuf();
    text = all.str();
  }
  const auto refuse = [&](const std::string& why) {
    return Error("cannot continue thermo table '" + path_ + "': " + why +
                 " (give `append no` to start a new one)");
  };
  // The complete lines (a partial last line is what a killed run left: dropped).
  std::vector<std::pair<std::size_t, std::size_t>> lines;  // begin, end (after the newline)
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t newline = text.find('\n', begin);
    if (newline == std::string::npos) break;
    lines.push_back({begin, newline + 1});
    begin = newline + 1;
  }
  if (lines.empty()) {  // no row was ever written (or not even the whole header): a new table
    errno = 0;
    out_.open(path_, std::ios::trunc);
    if (!out_)
      throw Error("cannot open thermo table '" + path_ + "'" +
                  (errno != 0 ? ": " + std::string(std::strerror(errno)) : std::string()));
    return;
  }
  std::vector<std::string> header = words_of(text.substr(0, lines[0].second));
  if (header.size() < 2 || header.back() != kStageColumn)
    throw refuse("its first line is not a header of thermo keywords ending with 'stage'");
  header.pop_back();
  const auto step_column = std::find(header.begin(), header.end(), "step");
  if (step_column == header.end())
    throw refuse("it has no step column, so the rows after the restart's step cannot be told");
  const std::size_t at = static_cast<std::size_t>(step_column - header.begin());
  std::size_t kept = lines.size();
  long last_kept = -1;
  while (kept > 1) {
    const std::vector<std::string> row = words_of(
        text.substr(lines[kept - 1].first, lines[kept - 1].second - lines[kept - 1].first));
    char* end = nullptr;
    const long row_step =
        row.size() == header.size() + 1 ? std::strtol(row[at].c_str(), &end, 10) : -1;
    if (row.size() != header.size() + 1 || end == row[at].c_str() || *end != '\0')
      throw refuse("line " + std::to_string(kept) + " is not a row of its columns");
    if (row_step <= step) {
      last_kept = row_step;
      break;
    }
    --kept;
  }
  on_disk_ = lines[kept - 1].second;
  std::error_code ec;
  std::filesystem::resize_file(path_, on_disk_, ec);
  if (ec) throw Error("cannot continue thermo table '" + path_ + "': " + ec.message());
  errno = 0;
  out_.open(path_, std::ios::app);
  if (!out_)
    throw Error("cannot open thermo table '" + path_ + "'" +
                (errno != 0 ? ": " + std::string(std::strerror(errno)) : std::string()));
  columns_ = header;
  written_ = last_kept >= 0;
  last_step_ = last_kept;
}

ThermoTable::~ThermoTable() {
  // Never throws: a write error was reported when it happened, or by end_of_run.
  if (out_.is_open()) out_.flush();
}

void ThermoTable::check(const char* doing) {
  if (out_) return;
  const int error = errno;
  out_.close();
  // What reached the disk of the failed write is a partial row: cut it off.
  std::error_code ignored;
  std::filesystem::resize_file(path_, on_disk_, ignored);
  throw Error(std::string("cannot ") + doing + " thermo table '" + path_ + "'" +
              (error != 0 ? ": " + std::string(std::strerror(error)) : ": disk full?"));
}

void ThermoTable::write_row(long step, const std::vector<std::string>& keywords,
                            const std::function<double(const std::string&)>& value,
                            const std::string& stage, bool flush) {
  if (!out_.is_open()) return;  // closed by an earlier failure, already reported
  if (written_ && step == last_step_) return;
  errno = 0;
  if (columns_.empty()) {
    columns_ = keywords;
    std::string header;
    for (const std::string& k : columns_) append_cell(header, k, table_format(k).width());
    append_cell(header, kStageColumn, 0);
    out_ << header << '\n';
    pending_ += header.size() + 1;
  }
  std::string row;
  for (const std::string& k : columns_) {
    const CellFormat format = table_format(k);
    append_cell(row, format.format(value(k)), format.width());
  }
  append_cell(row, stage, 0);
  out_ << row << '\n';
  pending_ += row.size() + 1;
  last_step_ = step;
  written_ = true;
  check("write");
  if (flush) this->flush();
}

void ThermoTable::flush() {
  if (!out_.is_open()) return;
  errno = 0;
  out_.flush();
  check("write");
  on_disk_ += pending_;
  pending_ = 0;
}

}  // namespace polydem
