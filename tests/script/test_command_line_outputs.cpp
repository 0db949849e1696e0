// The files the command line makes polydem write (command_line_outputs): for every pair of the
// flags that name files (-log, -screen, -plog, -pscreen), with values that make them name one
// file (X and X, X.K and X, X and X.K), and for every partition count from none to three,
// the outputs are refused with both flags named exactly when the documented naming
// (manual/command_line.md: FILE, FILE.K, log.polydem.K, screen.K, tmp.polydem.variable) makes two
// of them one file; other combinations are accepted. The model below is that documented naming,
// written independently of the code.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>

#include "script/command_line.hpp"
#include "util/error.hpp"

namespace {

namespace fs = std::filesystem;
using polydem::script::parse_command_line;

const char* const kFlags[] = {"-log", "-screen", "-plog", "-pscreen"};

// The paths the manual says a command line writes (given flags and partition count; 0: no
// -partition), each path once per file.
std::vector<std::string> documented_outputs(const std::map<std::string, std::string>& flags,
                                            int partitions) {
  auto given = [&](const char* flag) {
    auto found = flags.find(flag);
    return found == flags.end() ? std::optional<std::string>() : found->second;
  };
  std::vector<std::string> paths;
  const std::string log = given("-log").value_or("log.polydem");
  if (log != "none") paths.push_back(log);
  if (given("-screen")) paths.push_back(*given("-screen"));
  if (partitions == 0) return paths;
  for (int k = 0; k < partitions; ++k) {
    const std::string screen = given("-pscreen").value_or(given("-screen").value_or("screen"));
    if (screen != "none") paths.push_back(screen + "." + std::to_string(k));
    const std::string plog = given("-plog").value_or(given("-log").value_or("log.polydem"));
    if (plog != "none") paths.push_back(plog + "." + std::to_string(k));
  }
  paths.push_back("tmp.polydem.variable");
  return paths;
}

bool has_duplicate(const std::vector<std::string>& paths) {
  return std::set<std::string>(paths.begin(), paths.end()).size() != paths.size();
}

class CommandLineOutputs : public ::testing::Test {
protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("polydem_outputs_" + std::to_string(::getpid()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
    previous_ = fs::current_path();
    fs::current_path(folder_);
  }
  void TearDown() override {
    fs::current_path(previous_);
    fs::remove_all(folder_);
  }
  fs::path folder_, previous_;
};

}  // namespace

TEST_F(CommandLineOutputs, EveryPairOfFlagsNamingOneFileIsRefusedWithBothNamed) {
  int refused = 0, accepted = 0;
  for (int partitions = 0; partitions <= 3; ++partitions) {
    for (const char* first : kFlags) {
      for (const char* second : kFlags) {
        if (std::string(first) >= std::string(second)) continue;  // each pair once
        const bool partition_flag =
            std::string(first).substr(0, 3) == "-pl" || std::string(first) == "-pscreen" ||
            std::string(second).substr(0, 3) == "-pl" || std::string(second) == "-pscreen";
        if (partitions == 0 && partition_flag) continue;  // -plog, -pscreen need -partition
        // X and X; X.K and X; X and X.K.
        std::vector<std::pair<std::string, std::string>> values = {{"out", "out"}};
        for (int k = 0; k < 3; ++k) {
          values.push_back({"out." + std::to_string(k), "out"});
          values.push_back({"out", "out." + std::to_string(k)});
        }
        for (const auto& [a, b] : values) {
          std::vector<std::string> args = {first, a, second, b};
          if (partitions > 0) {
            args.insert(args.end(), {"-partition", std::to_string(partitions) + "x1", "-in", "d"});
          }
          const std::string shown = std::string(first) + " " + a + " " + second + " " + b +
                                    " with " + std::to_string(partitions) + " partitions";
          const bool collide =
              has_duplicate(documented_outputs({{first, a}, {second, b}}, partitions));
          try {
            polydem::script::command_line_outputs(parse_command_line(args));
            EXPECT_FALSE(collide) << shown << ": accepted";
            ++accepted;
          } catch (const polydem::Error& error) {
            EXPECT_TRUE(collide) << shown << ": refused: " << error.what();
            const std::string message = error.what();
            EXPECT_NE(message.find("(" + std::string(first) + " " + a + ")"), std::string::npos)
                << shown << ": " << message;
            EXPECT_NE(message.find("(" + std::string(second) + " " + b + ")"), std::string::npos)
                << shown << ": " << message;
            EXPECT_NE(message.find("are one file"), std::string::npos) << message;
            ++refused;
          }
        }
      }
    }
  }
  // Both outcomes occur (the matrix is not trivially one-sided).
  EXPECT_GT(refused, 20);
  EXPECT_GT(accepted, 20);
}

TEST_F(CommandLineOutputs, ADefaultNameOrTheHandoutTakenByAFlagIsRefusedToo) {
  const struct {
    std::vector<std::string> args;
    std::string named;
  } cases[] = {
      {{"-screen", "log.polydem"}, "the default log.polydem"},
      {{"-screen", "log.polydem.1", "-partition", "2x1", "-in", "d"}, "the default log.polydem.K"},
      {{"-log", "screen.0", "-partition", "1x1", "-in", "d"}, "the default screen.K"},
      {{"-log", "tmp.polydem.variable", "-partition", "1x1", "-in", "d"}, "its fixed name"},
  };
  for (const auto& c : cases) {
    try {
      polydem::script::command_line_outputs(parse_command_line(c.args));
      ADD_FAILURE() << c.args[1] << ": accepted";
    } catch (const polydem::Error& error) {
      EXPECT_NE(std::string(error.what()).find(c.named), std::string::npos) << error.what();
    }
  }
}

TEST_F(CommandLineOutputs, OneFileUnderTwoSpellingsOrThroughALinkIsOneFile) {
  fs::create_directories("logs");
  EXPECT_THROW(polydem::script::command_line_outputs(
                   parse_command_line({"-log", "logs/run.txt", "-screen", "./logs//run.txt"})),
               polydem::Error);
  std::ofstream("real.txt") << "";
  fs::create_symlink("real.txt", "link.txt");
  EXPECT_THROW(polydem::script::command_line_outputs(
                   parse_command_line({"-log", "real.txt", "-screen", "link.txt"})),
               polydem::Error);
  EXPECT_NO_THROW(polydem::script::command_line_outputs(
      parse_command_line({"-log", "real.txt", "-screen", "other.txt"})));
}

TEST_F(CommandLineOutputs, AThousandPartitionsAreCheckedInLinearTime) {
  // 2002 files (the universe log, 1000 logs and screens, the handout), one look-up each: well under
  // a second (every pair compared by same_file was two million look-ups).
  const auto start = std::chrono::steady_clock::now();
  const auto files = polydem::script::command_line_outputs(
      parse_command_line({"-partition", "1000x1", "-in", "d"}));
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_EQ(files.size(), 2002u);
  EXPECT_LT(seconds, 1.0);
}
