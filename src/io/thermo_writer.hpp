#pragma once
// Thermo output (LAMMPS look): at the start of every run a header line with the keyword names,
// then a row of values when the interval is due (every N steps, or every DE of axial strain
// during a shear) and at the last step of every run. Each row goes to the screen and the log,
// flushed at once (unless `thermo_modify flush no`) so that a long run can be followed with
// `tail -f`, and optionally to a plain table file (io/thermo_table.hpp).
//
// Columns are thermo keywords (analysis/thermo.hpp) or v_NAME, the value of the deck's
// equal-style variable NAME when the row is written (as in LAMMPS).
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io/output_interval.hpp"
#include "io/thermo_format.hpp"
#include "io/thermo_table.hpp"
#include "sim/component.hpp"

namespace polydem {

// The values of v_NAME columns: the deck's variables (the script layer implements it).
class ThermoVariables {
public:
  virtual ~ThermoVariables() = default;
  // Throws polydem::Error when NAME is not an equal-style variable now.
  virtual void check(const std::string& name) const = 0;
  virtual double value(const std::string& name) = 0;
};

class ThermoWriter : public Writer {
public:
  static constexpr const char* kId = "thermo";
  ThermoWriter();

  void set_interval(OutputInterval interval) { interval_ = interval; }
  const OutputInterval& interval() const { return interval_; }
  // Throws polydem::Error naming an unknown or repeated keyword (with the valid ones).
  void set_keywords(std::vector<std::string> keywords);
  const std::vector<std::string>& keywords() const { return keywords_; }
  void set_variables(std::unique_ptr<ThermoVariables> variables) {
    variables_ = std::move(variables);
  }
  ThermoFormats& formats() { return formats_; }
  void set_flush(bool flush) { flush_ = flush; }
  bool flush() const { return flush_; }

  // Plain-table copy of the rows; "none" stops it. The file is created (truncated) here.
  void set_table(const std::string& path);
  // The same, continuing the table in `path` from the current step (ThermoTable's continuing
  // constructor; a missing file is created). Throws polydem::Error when the file is not a
  // table that can be continued, or one of its columns is no thermo keyword.
  void continue_table(const std::string& path, const Simulation& sim);
  const ThermoTable* table() const { return table_.get(); }
  // True when the table has its columns and they are not the keywords now chosen.
  bool table_keeps_other_columns() const;

  std::string header() const;
  std::string row(const class Simulation& sim);

  void start_of_run(const Simulation& sim) override;
  void after_step(const Simulation& sim, bool last) override;
  bool due(const Simulation& sim, bool last) const override;
  void end_of_run(const Simulation& sim) override;

private:
  double value(const Simulation& sim, const std::string& keyword);
  void write_row(const Simulation& sim);
  OutputInterval interval_;
  long last_written_ = -1;
  std::vector<std::string> keywords_;
  std::unique_ptr<ThermoVariables> variables_;
  ThermoFormats formats_;
  bool flush_ = true;
  std::unique_ptr<ThermoTable> table_;
  std::map<std::string, double> row_values_;  // the values of the row being written
};

// The simulation's thermo writer, created with the defaults on first use.
ThermoWriter& thermo_writer(Simulation& sim);

// Every thermo keyword and "v_NAME", for messages.
std::vector<std::string> thermo_column_names();

}  // namespace polydem
