#include "script/universe.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>
#include <utility>

#include "util/error.hpp"
#include "util/locked_file.hpp"

namespace polydem::script {

namespace {

const char* const kHandoutHeader =
    "polydem handout of universe/uloop values (safe to delete when no run uses it)";

// A whole number of at most 12 digits (a sweep or value index); false for anything else.
bool parse_long(const std::string& text, long& value) {
  if (text.empty() || text.size() > 12) return false;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  }
  value = std::stol(text);
  return true;
}

// A positive count of partitions or processes (at most 6 digits); 0 for anything else.
int positive_count(const std::string& text) {
  long value = 0;
  return text.size() <= 6 && parse_long(text, value) ? static_cast<int>(value) : 0;
}

}  // namespace

std::vector<int> parse_partition_sizes(const std::vector<std::string>& words) {
  if (words.empty()) throw Error("-partition needs MxN (M partitions of N processes) or N");
  std::vector<int> sizes;
  for (const std::string& word : words) {
    std::size_t times = word.find('x');
    int count = times == std::string::npos ? 1 : positive_count(word.substr(0, times));
    int size = positive_count(times == std::string::npos ? word : word.substr(times + 1));
    if (count == 0 || size == 0) {
      throw Error(
          "-partition expects MxN (M partitions of N processes) or N, with M, N >= 1;"
          " got '" +
          word + "'");
    }
    sizes.insert(sizes.end(), static_cast<std::size_t>(count), size);
  }
  return sizes;
}

HandoutStep take_from_handout(const std::string& text, const std::string& run_id, long sweep,
                              long partitions) {
  // Every run's sweeps, in the order the runs first appear (the oldest first).
  std::vector<std::string> runs;
  std::map<std::string, std::map<long, long>> next_free;  // run -> sweep -> lowest free index
  auto add = [&](const std::string& run, long number, long index) {
    if (next_free.find(run) == next_free.end()) runs.push_back(run);
    next_free[run][number] = index;
  };
  auto damaged = [](const std::string& line) {
    return Error(std::string("the handout file ") + kHandoutFile + " is damaged (line '" + line +
                 "'): stop every partition, delete it and start again");
  };
  std::istringstream lines(text);
  std::string line, current_run;
  std::getline(lines, line);  // the header
  // A file of that name that polydem did not write: its text is not lost to the handout.
  if (!text.empty() && line != kHandoutHeader)
    throw Error(std::string("'") + kHandoutFile +
                "' is not a polydem handout file (its first line is not '" + kHandoutHeader +
                "'): polydem does not write into it; move it away or run in another folder");
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::vector<std::string> w;
    for (std::string word; words >> word;) w.push_back(word);
    if (w.empty()) continue;
    std::string run = current_run;
    std::size_t at = 0;
    if (w[0] == "run" && w.size() >= 2) {
      run = w[1];
      at = 2;
      if (w.size() == 2) {  // the older form: the run's sweeps follow on lines of their own
        current_run = run;
        continue;
      }
    }
    long number = 0, index = 0;
    const bool parsed = w.size() == at + 4 && w[at] == "sweep" && w[at + 2] == "next" &&
                        parse_long(w[at + 1], number) && parse_long(w[at + 3], index);
    if (!parsed || run.empty()) throw damaged(line);
    add(run, number, index);
  }
  if (next_free.find(run_id) == next_free.end()) runs.push_back(run_id);
  std::map<long, long>& mine = next_free[run_id];
  auto found = mine.find(sweep);
  HandoutStep step;
  step.index = found == mine.end() ? partitions : found->second;
  mine[sweep] = step.index + 1;
  // This run last (the most recent), after the newest kHandoutRunsKept - 1 others.
  runs.erase(std::find(runs.begin(), runs.end(), run_id));
  if (runs.size() >= kHandoutRunsKept)
    runs.erase(runs.begin(), runs.end() - static_cast<long>(kHandoutRunsKept - 1));
  runs.push_back(run_id);
  std::ostringstream out;
  out << kHandoutHeader << '\n';
  for (const std::string& run : runs)
    for (const auto& [number, index] : next_free[run])
      out << "run " << run << " sweep " << number << " next " << index << '\n';
  step.text = out.str();
  return step;
}

Universe::Universe(int partitions, int partition, std::string handout_path, std::string run_id,
                   Reporter reporter)
    : partitions_(partitions),
      partition_(partition),
      handout_path_(std::move(handout_path)),
      run_id_(std::move(run_id)),
      reporter_(std::move(reporter)) {
  if (partitions < 1 || partition < 0 || partition >= partitions) {
    throw Error("partition " + std::to_string(partition) + " of " + std::to_string(partitions) +
                " does not exist");
  }
  if (handout_path_.empty() || run_id_.empty()) {
    throw Error("a partitioned run needs a handout file and a run id");
  }
}

long Universe::start_sweep() {
  ++sweep_;
  local_next_ = partitions_;
  return partition_;
}

long Universe::take_next(const std::function<std::string(long)>& describe) {
  if (!partitioned()) return local_next_++;
  long index = 0;
  update_locked_file(handout_path_, [&](const std::string& text) {
    HandoutStep step = take_from_handout(text, run_id_, sweep_, partitions_);
    index = step.index;
    if (reporter_) reporter_(describe(index));
    return step.text;
  });
  return index;
}

void Universe::report(const std::string& line) {
  if (!partitioned() || !reporter_) return;
  update_locked_file(handout_path_, [&](const std::string& text) {
    reporter_(line);
    return text;
  });
}

}  // namespace polydem::script
