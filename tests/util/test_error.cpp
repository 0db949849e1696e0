// The messages of polydem::Error: a quoted argument or a word longer than a line a person reads
// (a 900 KB argument made a 1.8 MB error) is cut to its start and its length, once, whatever
// wraps the message later; short messages, prose with apostrophes and UTF-8 stay whole.
#include <gtest/gtest.h>

#include <string>

#include "util/error.hpp"

using polydem::Error;

TEST(ErrorMessage, ALongQuotedArgumentIsCutToItsStartAndLength) {
  const std::string argument(900000, 'x');
  const Error error("unknown name '" + argument + "' in '" + argument + " + 1'");
  const std::string message = error.what();
  EXPECT_LT(message.size(), 600u) << message.size();
  EXPECT_EQ(message, "unknown name '" + std::string(100, 'x') + "..." + std::string(97, 'x') +
                         "' (900000 characters) in '" + std::string(100, 'x') + "..." +
                         std::string(93, 'x') + " + 1' (900004 characters)");
}

TEST(ErrorMessage, CuttingIsDoneOnceThoughTheInterpreterWrapsTheMessage) {
  const Error inner("unknown keyword '" + std::string(5000, 'k') + "' (available: a, b)");
  const Error wrapped(std::string("test.in:3: shear: ") + inner.what());
  EXPECT_EQ(std::string(wrapped.what()), std::string("test.in:3: shear: ") + inner.what());
  const Error again(std::string("in.x:1: ") + wrapped.what());
  EXPECT_EQ(std::string(again.what()), std::string("in.x:1: ") + wrapped.what());
}

TEST(ErrorMessage, ALongWordOutsideQuotesIsCutToo) {
  const Error error("expected a number, got " + std::string(10000, '9') + " in the deck");
  EXPECT_EQ(std::string(error.what()), "expected a number, got " + std::string(100, '9') + "..." +
                                           std::string(97, '9') +
                                           " (10000 characters) in the deck");
}

TEST(ErrorMessage, ShortQuotesProseAndUtf8StayWhole) {
  const std::string prose =
      "uloop variable 'm' has 6 values on partition 1, but partition 0 defined the same sweep "
      "(the deck's sweep 1) with 4 values: every partition must give a sweep the same values "
      "(does a -var or an if differ between partitions?), or members would be lost; 'ok'";
  EXPECT_EQ(std::string(Error(prose).what()), prose);
  // A quote of 301 two-byte characters is cut at character boundaries.
  std::string accents;
  for (int k = 0; k < 301; ++k) accents += "\xc3\xa9";  // é
  const std::string message = Error("bad name '" + accents + "'").what();
  const std::size_t dots = message.find("...");
  const std::string start = message.substr(10, dots - 10);
  const std::string end = message.substr(dots + 3, message.find("' (") - dots - 3);
  EXPECT_EQ(start.size() % 2, 0u);
  EXPECT_EQ(end.size() % 2, 0u);
  EXPECT_EQ(end.substr(0, 2), "\xc3\xa9");
  EXPECT_NE(message.find("(602 characters)"), std::string::npos) << message;
}

TEST(ErrorMessage, AMessageOfUnclosedQuotesIsShortenedInLinearTime) {
  std::string quotes;
  for (int k = 0; k < 200000; ++k) quotes += " '";
  const Error error("bad" + quotes);  // must return at once, not after 10^10 steps
  EXPECT_GT(std::string(error.what()).size(), 0u);
}
