// Every registered command brings its manual page (with the six LAMMPS sections, in order) and
// its test file. A new command without them fails here, naming what is missing.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "script/manual.hpp"
#include "script/registry.hpp"

namespace {

const std::filesystem::path kSource = POLYDEM_SOURCE_DIR;
const std::vector<std::string> kSections = {"## Syntax",           "## Examples",
                                            "## Description",      "## Restrictions",
                                            "## Related commands", "## Default"};

std::vector<std::string> registered_commands() {
  polydem::script::Registry registry;
  polydem::script::register_all_commands(registry);
  return registry.names();
}

std::vector<std::string> lines_of(const std::filesystem::path& path) {
  std::ifstream file(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);) lines.push_back(line);
  return lines;
}

// The section headings ("## ...") of a page, in order.
std::vector<std::string> headings(const std::vector<std::string>& lines) {
  std::vector<std::string> found;
  for (const std::string& line : lines) {
    if (line.rfind("## ", 0) == 0) found.push_back(line);
  }
  return found;
}

}  // namespace

TEST(RegistryCoverage, TheLanguageCommandsAreRegistered) {
  std::vector<std::string> names = registered_commands();
  for (const char* name : {"variable", "print", "include", "label", "jump", "next", "if", "log",
                           "echo", "clear", "quit"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
}

TEST(RegistryCoverage, EveryCommandHasAManualPageWithTheSixSectionsInOrder) {
  for (const std::string& name : registered_commands()) {
    std::filesystem::path page = kSource / "manual" / "commands" / (name + ".md");
    ASSERT_TRUE(std::filesystem::exists(page)) << "missing manual page " << page;
    std::vector<std::string> lines = lines_of(page);
    ASSERT_FALSE(lines.empty()) << page;
    EXPECT_EQ(lines.front(), "# " + name) << page;
    EXPECT_EQ(headings(lines), kSections) << page << " must have exactly these sections in order";
  }
}

TEST(RegistryCoverage, EveryCommandHasATestFile) {
  for (const std::string& name : registered_commands()) {
    std::filesystem::path test = kSource / "tests" / "commands" / ("test_" + name + ".cpp");
    EXPECT_TRUE(std::filesystem::exists(test)) << "missing command test " << test;
  }
}

TEST(RegistryCoverage, EveryCommandHasASummaryAndAnEmbeddedManualPage) {
  polydem::script::Registry registry;
  polydem::script::register_all_commands(registry);
  for (const auto& [name, command] : registry.all()) {
    EXPECT_FALSE(command.summary.empty()) << name;
    EXPECT_EQ(command.summary.find('\n'), std::string::npos) << name << ": one line";
    std::optional<std::string> page = polydem::script::manual_page(name);
    ASSERT_TRUE(page.has_value()) << name << " has no embedded page: re-run CMake";
    std::ifstream file(kSource / "manual" / "commands" / (name + ".md"));
    std::ostringstream text;
    text << file.rdbuf();
    EXPECT_EQ(*page, text.str()) << name << ": the embedded page differs from the file";
  }
}

// The manual's index (manual/README.md, "Commands by task") links every command's page, so a
// reader who starts there finds each of them.
TEST(RegistryCoverage, TheManualIndexLinksEveryCommand) {
  std::ifstream file(kSource / "manual" / "README.md");
  std::ostringstream text;
  text << file.rdbuf();
  for (const std::string& name : registered_commands()) {
    EXPECT_NE(text.str().find("](commands/" + name + ".md)"), std::string::npos)
        << "manual/README.md does not link commands/" << name << ".md";
  }
}
