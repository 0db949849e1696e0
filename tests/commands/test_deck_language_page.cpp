// manual/deck_language.md shows the language by examples: every ```polydem block is a deck,
// and the block after it (```output or ```error) is exactly what it prints on the screen, or
// the error it stops with (as main() prints it). Each runs in a fresh engine, in a scratch
// folder that holds examples/language/language_included.in, as the deck "in.example".
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "script/interpreter.hpp"
#include "script/registry.hpp"
#include "sim/simulation.hpp"
#include "util/error.hpp"
#include "util/log.hpp"

namespace {

namespace fs = std::filesystem;

struct Block {
  std::string kind;  // polydem, output, error, or another info string
  std::string text;
  int line = 0;  // of the page, where the block's fence opens
};

std::vector<Block> fenced_blocks(const std::string& page) {
  std::vector<Block> blocks;
  std::istringstream lines(page);
  bool inside = false;
  int number = 0;
  for (std::string line; std::getline(lines, line);) {
    ++number;
    if (line.rfind("```", 0) == 0) {
      if (!inside) blocks.push_back({line.substr(3), "", number});
      inside = !inside;
      continue;
    }
    if (inside) blocks.back().text += line + "\n";
  }
  return blocks;
}

// What the deck prints on the screen, or "ERROR: message" when it stops with an error.
std::string run_example(const std::string& deck) {
  const fs::path folder =
      fs::temp_directory_path() / ("polydem_language_page_" + std::to_string(::getpid()));
  fs::remove_all(folder);
  fs::create_directories(folder);
  fs::copy_file(fs::path(POLYDEM_SOURCE_DIR) / "examples/language/language_included.in",
                folder / "language_included.in");
  const fs::path previous = fs::current_path();
  fs::current_path(folder);
  std::string screen;
  {
    polydem::Log log;
    log.set_screen(false);
    log.set_capture(&screen);
    polydem::script::Registry registry;
    polydem::script::register_all_commands(registry);
    polydem::Simulation sim(log);
    polydem::script::Interpreter interpreter(registry, sim, log);
    try {
      interpreter.run_text(deck, "in.example");
    } catch (const polydem::Error& error) {
      screen += std::string("ERROR: ") + error.what() + "\n";
    }
    log.set_capture(nullptr);
  }
  fs::current_path(previous);
  fs::remove_all(folder);
  return screen;
}

}  // namespace

TEST(DeckLanguagePage, EveryExamplePrintsWhatThePageSaysItPrints) {
  std::ifstream file(fs::path(POLYDEM_SOURCE_DIR) / "manual/deck_language.md");
  std::ostringstream page;
  page << file.rdbuf();
  const std::vector<Block> blocks = fenced_blocks(page.str());
  int examples = 0;
  for (std::size_t k = 0; k < blocks.size(); ++k) {
    if (blocks[k].kind != "polydem") continue;
    ++examples;
    ASSERT_LT(k + 1, blocks.size()) << "the example at line " << blocks[k].line << " has no result";
    const Block& expected = blocks[k + 1];
    ASSERT_TRUE(expected.kind == "output" || expected.kind == "error")
        << "the example at line " << blocks[k].line
        << " is not followed by an ```output or ```error block";
    const std::string printed = run_example(blocks[k].text);
    const std::size_t error = printed.rfind("ERROR: ");
    if (expected.kind == "error")
      EXPECT_EQ(error == std::string::npos ? printed : printed.substr(error), expected.text)
          << "deck_language.md:" << blocks[k].line;
    else
      EXPECT_EQ(printed, expected.text) << "deck_language.md:" << blocks[k].line;
  }
  EXPECT_GE(examples, 12);
}

TEST(DeckLanguagePage, IsLinkedFromTheManualIndexAndTheReadme) {
  for (const char* index : {"manual/README.md", "README.md"}) {
    std::ifstream file(fs::path(POLYDEM_SOURCE_DIR) / index);
    std::ostringstream text;
    text << file.rdbuf();
    EXPECT_NE(text.str().find("deck_language.md)"), std::string::npos) << index;
  }
}
