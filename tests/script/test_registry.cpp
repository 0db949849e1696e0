// The command registry.
#include <gtest/gtest.h>

#include "script/language_commands.hpp"
#include "script/registry.hpp"
#include "util/error.hpp"

using polydem::script::Command;
using polydem::script::Registry;

namespace {

Command command(const std::string& name) {
  return Command{name, "summary of " + name,
                 [](polydem::script::Context&, const polydem::script::Args&) {}};
}

}  // namespace

TEST(Registry, FindsAddedCommandsAndListsThemSorted) {
  Registry registry;
  registry.add(command("zeta"));
  registry.add(command("alpha"));
  ASSERT_NE(registry.find("alpha"), nullptr);
  EXPECT_EQ(registry.find("alpha")->summary, "summary of alpha");
  EXPECT_EQ(registry.find("beta"), nullptr);
  EXPECT_EQ(registry.names(), (std::vector<std::string>{"alpha", "zeta"}));
  EXPECT_EQ(registry.all().size(), 2u);
}

TEST(Registry, NameTakenTwiceIsAnError) {
  Registry registry;
  registry.add(command("print"));
  try {
    registry.add(command("print"));
    FAIL() << "no error";
  } catch (const polydem::Error& error) {
    EXPECT_STREQ(error.what(), "command 'print' is registered twice");
  }
}

TEST(Registry, CommandNeedsANameAndABody) {
  Registry registry;
  EXPECT_THROW(registry.add(command("")), polydem::Error);
  EXPECT_THROW(registry.add(Command{"empty", "no body", nullptr}), polydem::Error);
}

TEST(Registry, LanguageCommandsAreAllInTheFullRegistry) {
  Registry language;
  polydem::script::register_language_commands(language);
  Registry all;
  polydem::script::register_all_commands(all);
  EXPECT_EQ(language.names().size(), 11u);
  for (const std::string& name : language.names()) EXPECT_NE(all.find(name), nullptr) << name;
}
