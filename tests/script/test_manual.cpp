// The manual pages embedded at build time.
#include <gtest/gtest.h>

#include <algorithm>

#include "script/manual.hpp"

TEST(Manual, PagesAreEmbeddedSortedAndStartWithTheirName) {
  std::vector<std::string> names = polydem::script::manual_page_names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  EXPECT_NE(std::find(names.begin(), names.end(), "print"), names.end());
  for (const std::string& name : names) {
    std::optional<std::string> page = polydem::script::manual_page(name);
    ASSERT_TRUE(page.has_value());
    EXPECT_EQ(page->rfind("# " + name + "\n", 0), 0u) << name;
  }
}

TEST(Manual, UnknownCommandHasNoPage) {
  EXPECT_FALSE(polydem::script::manual_page("no_such_command").has_value());
  EXPECT_FALSE(polydem::script::manual_page("").has_value());
}

TEST(Manual, PagesKeepEveryCharacter) {
  std::optional<std::string> page = polydem::script::manual_page("print");
  ASSERT_TRUE(page.has_value());
  EXPECT_NE(page->find("print \"\"\"triple quoted with \"inner\" quotes\"\"\""), std::string::npos);
  EXPECT_NE(page->find("## Default"), std::string::npos);
}
