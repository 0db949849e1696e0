#pragma once
// Placeholder: the Simulation owns the state and components and runs the step loop.
namespace polydem {
class Log;
class Simulation {
public:
  explicit Simulation(Log& log) : log_(&log) {}
  void clear() {}
  Log& log() const { return *log_; }
private:
  Log* log_;
};
}  // namespace polydem
