#include <filesystem>

#include "fixture.hpp"
#include "io/dump_writer.hpp"

TEST_F(DeckTest, UndumpStopsTheDump) {
  const std::string dir = std::filesystem::path(write_file("x", "")).parent_path().string();
  run("shape sq vertices 0 0 2 0 2 2 0 2 scale 1.0e-3\n"
      "material steel density 7800 kn 1.0e8 ks 5.0e7 friction 0.5\n"
      "create_particles single sq 0 0\n"
      "dump d particles 5 " +
      dir +
      "/p\n"
      "run 5\n"
      "undump d\n"
      "run 5\n");
  EXPECT_TRUE(std::filesystem::exists(dir + "/p_0000000005.vtp"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/p_0000000010.vtp"));
  EXPECT_EQ(sim().find_writer(polydem::DumpWriter::writer_id("d")), nullptr);
  // The ID is free again.
  run("dump d walls 5 " + dir + "/w\n");
  EXPECT_NE(sim().find_writer(polydem::DumpWriter::writer_id("d")), nullptr);
}

TEST_F(DeckTest, UndumpOfUnknownIdIsAnError) {
  expect_error("undump nope\n", R"(test\.in:1: undump: no dump with ID 'nope')");
  expect_error("undump\n", "expected 1 argument: undump ID");
  // thermo is a writer but not a dump: undump does not touch it.
  expect_error("thermo 10\nundump thermo\n", "no dump with ID 'thermo'");
}
