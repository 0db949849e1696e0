// The command line of the executable (the executable itself is tested in tests/decks).
#include <gtest/gtest.h>

#include "script/command_line.hpp"
#include "util/error.hpp"

using polydem::script::CommandLine;
using polydem::script::Echo;
using polydem::script::parse_command_line;

TEST(CommandLine, DefaultsReadStandardInputLogToLogPolydemAndEchoToTheLog) {
  CommandLine line = parse_command_line({});
  EXPECT_EQ(line.input, "");
  EXPECT_EQ(line.log_file, "log.polydem");
  EXPECT_EQ(line.echo, Echo::log);
  EXPECT_TRUE(line.screen);
  EXPECT_FALSE(line.help);
}

TEST(CommandLine, ReadsEveryFlagAndItsShortForm) {
  CommandLine line =
      parse_command_line({"-in", "in.drained", "-var", "pc", "400e3", "800e3", "-v", "seed", "11",
                          "-log", "none", "-echo", "both", "-screen", "none"});
  EXPECT_EQ(line.input, "in.drained");
  ASSERT_EQ(line.variables.size(), 2u);
  EXPECT_EQ(line.variables[0].first, "pc");
  EXPECT_EQ(line.variables[0].second, (std::vector<std::string>{"400e3", "800e3"}));
  EXPECT_EQ(line.variables[1].second, std::vector<std::string>{"11"});
  EXPECT_EQ(line.log_file, "none");
  EXPECT_EQ(line.echo, Echo::both);
  EXPECT_FALSE(line.screen);
  EXPECT_EQ(parse_command_line({"-i", "x", "-l", "y", "-e", "none", "-sc", "none"}).input, "x");
}

TEST(CommandLine, VarValuesMayBeNegativeNumbers) {
  CommandLine line = parse_command_line({"-var", "x", "-1", "-2.5", "-in", "deck"});
  EXPECT_EQ(line.variables[0].second, (std::vector<std::string>{"-1", "-2.5"}));
  EXPECT_EQ(line.input, "deck");
}

TEST(CommandLine, HelpWithOrWithoutACommand) {
  EXPECT_TRUE(parse_command_line({"-h"}).help);
  EXPECT_EQ(parse_command_line({"-h"}).help_command, "");
  EXPECT_EQ(parse_command_line({"-help", "print"}).help_command, "print");
}

TEST(CommandLine, BadFlagsAreClearErrors) {
  auto error_of = [](const std::vector<std::string>& args) -> std::string {
    try {
      parse_command_line(args);
    } catch (const polydem::Error& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of({"-foo"}),
            "unknown command-line argument '-foo' (polydem -h lists the flags)");
  EXPECT_EQ(error_of({"in.deck"}),
            "unknown command-line argument 'in.deck' (polydem -h lists the flags)");
  EXPECT_EQ(error_of({"-in"}), "command-line flag -in needs a value");
  EXPECT_EQ(error_of({"-in", "-log", "x"}), "command-line flag -in needs a value");
  EXPECT_EQ(error_of({"-var", "x"}), "command-line flag -var x needs at least one value");
  EXPECT_EQ(error_of({"-echo", "loud"}), "-echo expects none, screen, log or both, got 'loud'");
  EXPECT_EQ(error_of({"-plog", "p"}), "-plog needs -partition");
  EXPECT_EQ(error_of({"-pscreen", "none", "-in", "x"}), "-pscreen needs -partition");
  // A flag given twice is an error, not the last one silently (-var is one per variable).
  EXPECT_EQ(error_of({"-in", "a.in", "-in", "b.in"}), "-in given twice (as '-in'): give it once");
  EXPECT_EQ(error_of({"-log", "a", "-l", "b"}), "-log given twice (as '-l'): give it once");
  EXPECT_EQ(error_of({"-screen", "none", "-sc", "x"}),
            "-screen given twice (as '-sc'): give it once");
  EXPECT_EQ(error_of({"-var", "a", "1", "-var", "b", "2"}), "no error");
}

TEST(CommandLine, ScreenTakesAFileAsInLammps) {
  CommandLine line = parse_command_line({"-screen", "out.txt"});
  EXPECT_TRUE(line.screen);
  EXPECT_EQ(line.screen_file, "out.txt");
}

TEST(CommandLine, PartitionReadsMxNWordsUpToTheNextFlag) {
  CommandLine line = parse_command_line(
      {"-partition", "2x1", "1", "-in", "in.sweep", "-plog", "logs/log", "-ps", "none"});
  EXPECT_EQ(line.partitions, (std::vector<int>{1, 1, 1}));
  EXPECT_EQ(line.input, "in.sweep");
  EXPECT_EQ(line.partition_log, "logs/log");
  EXPECT_EQ(line.partition_screen, "none");
  EXPECT_EQ(parse_command_line({"-p", "4x1", "-i", "deck"}).partitions.size(), 4u);
  EXPECT_TRUE(parse_command_line({"-in", "deck"}).partitions.empty());
}

TEST(CommandLine, PartitionsOfSeveralProcessesOrWithoutADeckFileAreErrors) {
  auto error_of = [](const std::vector<std::string>& args) -> std::string {
    try {
      parse_command_line(args);
    } catch (const polydem::Error& error) {
      return error.what();
    }
    return "no error";
  };
  EXPECT_EQ(error_of({"-partition", "2x2", "-in", "deck"}),
            "-partition: a partition of 2 processes cannot run: polydem is not "
            "domain-decomposed, so each partition is one process (with OMP_NUM_THREADS "
            "threads); use -partition Mx1");
  EXPECT_EQ(error_of({"-partition", "2x1"}),
            "-partition needs -in DECK: the partitions cannot all read standard input");
  EXPECT_EQ(error_of({"-partition", "-in", "deck"}),
            "-partition needs MxN (M partitions of N processes) or N");
  EXPECT_NE(error_of({"-partition", "2y1", "-in", "deck"}).find("got '2y1'"), std::string::npos);
}

TEST(CommandLine, BannerAndWallTimeLookLikeLammps) {
  EXPECT_EQ(polydem::script::banner().rfind("polydem (version ", 0), 0u);
  EXPECT_EQ(polydem::script::banner().back(), ')');
  EXPECT_EQ(polydem::script::wall_time_line(0.4), "Total wall time: 0:00:00");
  EXPECT_EQ(polydem::script::wall_time_line(3725.9), "Total wall time: 1:02:05");
}
