#include "io/thermo_writer.hpp"

#include <cstdio>

#include "analysis/thermo.hpp"
#include "io/files.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace polydem {

ThermoWriter::ThermoWriter() : Writer(kId), keywords_{"step", "time", "ke", "ncontacts"} {}

void ThermoWriter::set_keywords(std::vector<std::string> keywords) {
  if (keywords.empty()) throw Error("thermo_style custom needs at least one keyword");
  const auto known = thermo_keywords();
  for (const auto& k : keywords) {
    bool found = false;
    for (const auto& name : known) found = found || name == k;
    if (!found) throw Error("unknown thermo keyword '" + k + "'");
  }
  keywords_ = std::move(keywords);
}

void ThermoWriter::set_table(const std::string& path) {
  table_.reset();
  table_header_written_ = false;
  if (path == "none") return;
  ensure_parent_directory(path);
  auto file = std::make_unique<std::ofstream>(path, std::ios::trunc);
  if (!*file) throw Error("cannot open thermo table '" + path + "'");
  table_ = std::move(file);
}

std::string ThermoWriter::header() const {
  std::string line;
  char buf[64];
  for (const auto& k : keywords_) {
    std::snprintf(buf, sizeof buf, k == "step" ? "%10s " : "%14s ", k.c_str());
    line += buf;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

std::string ThermoWriter::row(const Simulation& sim) const {
  std::string line;
  char buf[64];
  for (const auto& k : keywords_) {
    double v = 0.0;
    thermo_value(sim, k, v);
    if (k == "step")
      std::snprintf(buf, sizeof buf, "%10ld ", static_cast<long>(v));
    else
      std::snprintf(buf, sizeof buf, "%14.7g ", v);
    line += buf;
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}

void ThermoWriter::write_row(const Simulation& sim) {
  if (last_written_ == sim.step) return;
  last_written_ = sim.step;
  const std::string text = row(sim);
  sim.log().line(text);
  if (table_) {
    *table_ << text << '\n';
    table_->flush();
  }
}

void ThermoWriter::start_of_run(const Simulation& sim) {
  const std::string text = header();
  sim.log().line(text);
  if (table_ && !table_header_written_) {
    *table_ << text << '\n';
    table_header_written_ = true;
  }
  last_written_ = -1;
  write_row(sim);
}

void ThermoWriter::after_step(const Simulation& sim, bool last) {
  if (last || (every_ > 0 && sim.step % every_ == 0)) write_row(sim);
}

ThermoWriter& thermo_writer(Simulation& sim) {
  if (auto* w = dynamic_cast<ThermoWriter*>(sim.find_writer(ThermoWriter::kId))) return *w;
  sim.add_writer(std::make_unique<ThermoWriter>());
  return *dynamic_cast<ThermoWriter*>(sim.find_writer(ThermoWriter::kId));
}

}  // namespace polydem
