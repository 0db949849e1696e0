#include "io/thermo_table.hpp"

#include <cerrno>
#include <cstring>
#include <filesystem>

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
