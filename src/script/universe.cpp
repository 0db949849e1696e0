#include "script/universe.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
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

namespace {

// One sweep of one run in the handout: the lowest free value index and, once a partition has
// defined it, its values (their count and a key of them) and that partition.
struct HandoutSweep {
  long next = -1;    // < 0: none taken yet (the first free index is the partition count)
  long values = -1;  // < 0: not recorded (a file of an older polydem)
  std::string key;
  long partition = -1;
};

// Every run's sweeps, in the order the runs first appear (the oldest first).
struct Handout {
  std::vector<std::string> runs;
  std::map<std::string, std::map<long, HandoutSweep>> sweeps;  // run -> sweep number -> sweep

  HandoutSweep& sweep(const std::string& run, long number) {
    if (sweeps.find(run) == sweeps.end()) runs.push_back(run);
    return sweeps[run][number];
  }
};

Error damaged(const std::string& line) {
  return Error(std::string("the handout file ") + kHandoutFile + " is damaged (line '" + line +
               "'): stop every partition, delete it and start again");
}

// "sweep S next I [values N key K partition P]" from word `at` of `w`.
bool parse_sweep(const std::vector<std::string>& w, std::size_t at, long& number,
                 HandoutSweep& sweep) {
  if (!(w.size() == at + 4 || w.size() == at + 10) || w[at] != "sweep" || w[at + 2] != "next" ||
      !parse_long(w[at + 1], number) || !parse_long(w[at + 3], sweep.next))
    return false;
  if (w.size() == at + 4) return true;
  sweep.key = w[at + 7];
  return w[at + 4] == "values" && parse_long(w[at + 5], sweep.values) && w[at + 6] == "key" &&
         w[at + 8] == "partition" && parse_long(w[at + 9], sweep.partition);
}

Handout parse_handout(const std::string& text) {
  Handout handout;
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
    long number = 0;
    HandoutSweep sweep;
    if (!parse_sweep(w, at, number, sweep) || run.empty()) throw damaged(line);
    handout.sweep(run, number) = sweep;
  }
  return handout;
}

// The text, with `run_id` last (the most recent) after the newest kHandoutRunsKept - 1 others.
std::string handout_text(Handout& handout, const std::string& run_id, long partitions) {
  std::vector<std::string>& runs = handout.runs;
  runs.erase(std::find(runs.begin(), runs.end(), run_id));
  if (runs.size() >= kHandoutRunsKept)
    runs.erase(runs.begin(), runs.end() - static_cast<long>(kHandoutRunsKept - 1));
  runs.push_back(run_id);
  std::ostringstream out;
  out << kHandoutHeader << '\n';
  for (const std::string& run : runs)
    for (const auto& [number, sweep] : handout.sweeps[run]) {
      out << "run " << run << " sweep " << number << " next "
          << (sweep.next >= 0 ? sweep.next : partitions);
      if (sweep.values >= 0)
        out << " values " << sweep.values << " key " << sweep.key << " partition "
            << sweep.partition;
      out << '\n';
    }
  return out.str();
}

}  // namespace

std::string sweep_key(const std::vector<std::string>& values) {
  // FNV-1a (64 bits) of the values, each ended by a NUL.
  std::uint64_t hash = 14695981039346656037ULL;
  for (const std::string& value : values) {
    for (char c : value) hash = (hash ^ static_cast<unsigned char>(c)) * 1099511628211ULL;
    hash = hash * 1099511628211ULL;
  }
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(hash));
  return text;
}

HandoutStep take_from_handout(const std::string& text, const std::string& run_id, long sweep,
                              long partitions) {
  Handout handout = parse_handout(text);
  HandoutSweep& mine = handout.sweep(run_id, sweep);
  HandoutStep step;
  step.index = mine.next >= 0 ? mine.next : partitions;
  mine.next = step.index + 1;
  step.text = handout_text(handout, run_id, partitions);
  return step;
}

std::string record_sweep_in_handout(const std::string& text, const std::string& run_id, long sweep,
                                    long partitions, const SweepValues& values, long partition) {
  Handout handout = parse_handout(text);
  HandoutSweep& recorded = handout.sweep(run_id, sweep);
  if (recorded.values >= 0 && (recorded.values != values.count || recorded.key != values.key)) {
    const std::string theirs = recorded.values != values.count
                                   ? "with " + std::to_string(recorded.values) + " values"
                                   : "with other values";
    throw Error(values.what + " has " + std::to_string(values.count) + " values on partition " +
                std::to_string(partition) + ", but partition " +
                std::to_string(recorded.partition) + " defined the same sweep (the deck's sweep " +
                std::to_string(sweep) + ") " + theirs +
                ": every partition must give a sweep the same values (does a -var or an if "
                "differ between partitions?), or members would be lost or run twice");
  }
  if (recorded.values < 0) {
    recorded.values = values.count;
    recorded.key = values.key;
    recorded.partition = partition;
  }
  return handout_text(handout, run_id, partitions);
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

long Universe::start_sweep(const SweepValues& values) {
  ++sweep_;
  local_next_ = partitions_;
  if (partitioned()) {
    update_locked_file(handout_path_, [&](const std::string& text) {
      return record_sweep_in_handout(text, run_id_, sweep_, partitions_, values, partition_);
    });
  }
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
