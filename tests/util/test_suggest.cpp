// The "did you mean" helper behind the errors for unknown commands, keywords and kinds.
#include <gtest/gtest.h>

#include "util/suggest.hpp"

using polydem::available_words;
using polydem::closest_word;
using polydem::edit_distance;

TEST(Suggest, EditDistanceCountsInsertionsDeletionsSubstitutionsAndSwaps) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("strian", "strain"), 1u);  // one swap of neighbours
  EXPECT_EQ(edit_distance("consolidat", "consolidate"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("ea", "ae"), 1u);
}

TEST(Suggest, ClosestWordIsATypoOrAnAbbreviationElseNothing) {
  const std::vector<std::string> commands = {"consolidate", "create_particles", "shear", "shape"};
  EXPECT_EQ(closest_word("consolidat", commands), "consolidate");
  EXPECT_EQ(closest_word("conslidate", commands), "consolidate");
  EXPECT_EQ(closest_word("sheer", commands), "shear");  // before "shape": fewer edits
  EXPECT_EQ(closest_word("create", commands), "create_particles");
  EXPECT_EQ(closest_word("walls", commands), "");
  EXPECT_EQ(closest_word("", commands), "");
  EXPECT_EQ(closest_word(std::string(200, 'a'), commands), "");
}

TEST(Suggest, AvailableWordsListsEveryCandidateAndTheSuggestion) {
  const std::vector<std::string> kinds = {"particles", "contacts", "walls"};
  EXPECT_EQ(available_words("particle", kinds),
            " (available: particles, contacts, walls; did you mean 'particles'?)");
  EXPECT_EQ(available_words("grains", kinds), " (available: particles, contacts, walls)");
}
