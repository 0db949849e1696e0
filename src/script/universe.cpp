#include "script/universe.hpp"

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

// A positive count of partitions or processes; 0 for anything else.
int positive_count(const std::string& text) {
  if (text.empty() || text.size() > 6) return 0;
  for (char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return 0;
  }
  return std::stoi(text);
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
  std::map<long, long> next_free;  // sweep -> its lowest value index not yet taken
  std::istringstream lines(text);
  std::string header, run;
  std::getline(lines, header);
  std::getline(lines, run);
  if (run == "run " + run_id) {
    for (std::string line; std::getline(lines, line);) {
      std::istringstream words(line);
      std::string sweep_word, next_word, extra;
      long number = 0, index = 0;
      if (!(words >> sweep_word >> number >> next_word >> index) || words >> extra ||
          sweep_word != "sweep" || next_word != "next") {
        throw Error(std::string("the handout file ") + kHandoutFile + " is damaged (line '" + line +
                    "'): stop every partition, delete it and start again");
      }
      next_free[number] = index;
    }
  }
  auto found = next_free.find(sweep);
  HandoutStep step;
  step.index = found == next_free.end() ? partitions : found->second;
  next_free[sweep] = step.index + 1;
  std::ostringstream out;
  out << kHandoutHeader << "\nrun " << run_id << '\n';
  for (const auto& [number, index] : next_free)
    out << "sweep " << number << " next " << index << '\n';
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
