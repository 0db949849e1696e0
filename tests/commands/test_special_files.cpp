// Files polydem would block on are refused before they are opened, with an error naming the
// command and the file: a pipe (FIFO) or a socket as the file of `print ... file`, `log`, a
// thermo table or the command line's outputs, and anything but a regular file as the deck of
// `include` or `jump FILE` (opening a pipe waits for its other end, forever if none comes).
// /dev/null stays a place to write to, as it was. An argument of 900 KB makes an error of a line.
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>

#include "fixture.hpp"
#include "script/command_line.hpp"

namespace {

// A listening-less UNIX socket file at `path`.
void make_socket(const std::string& path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un address{};
  address.sun_family = AF_UNIX;
  ASSERT_LT(path.size(), sizeof address.sun_path);
  path.copy(address.sun_path, path.size());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
  ::close(fd);
}

}  // namespace

TEST_F(DeckTest, OutputsThatWouldBlockArePipesAndSocketsAndAreRefused) {
  const std::string fifo = write_file("placeholder", "") + ".fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const std::string socket = std::filesystem::path(fifo).parent_path() / "s.sock";
  make_socket(socket);
  for (const std::string& special : {fifo, socket}) {
    const std::string kind = special == fifo ? "a pipe \\(FIFO\\)" : "a socket";
    expect_error("print hi file " + special + "\n",
                 "print: the print file '.*' is " + kind + ": polydem would wait on it");
    expect_error("print hi append " + special + "\n", "the print file '.*' is " + kind);
    expect_error("log " + special + "\n", "log: log file '.*' is " + kind);
    expect_error("thermo_modify table " + special + "\n", "thermo table '.*' is " + kind);
  }
  // A link to the pipe is the pipe.
  const std::string link = std::filesystem::path(fifo).parent_path() / "link";
  std::filesystem::create_symlink(fifo, link);
  expect_error("log " + link + "\n", "log file '.*link' is a pipe");
  // The command line's files, checked before any is opened.
  EXPECT_THROW(
      polydem::script::command_line_outputs(polydem::script::parse_command_line({"-screen", fifo})),
      polydem::Error);
  EXPECT_THROW(
      polydem::script::command_line_outputs(polydem::script::parse_command_line({"-log", socket})),
      polydem::Error);
}

TEST_F(DeckTest, DevNullStaysAPlaceToWriteTo) {
  run("print hi file /dev/null\nprint hi append /dev/null\nlog /dev/null\nlog none\n");
  // Also both command-line outputs at once: a device is no file whose lines could mix.
  EXPECT_NO_THROW(polydem::script::command_line_outputs(
      polydem::script::parse_command_line({"-log", "/dev/null", "-screen", "/dev/null"})));
}

TEST_F(DeckTest, IncludeAndJumpReadRegularFilesOnly) {
  const std::string fifo = write_file("placeholder", "") + ".fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  expect_error("include " + fifo + "\n",
               "include: include file '.*' is a pipe \\(FIFO\\): polydem reads decks from regular "
               "files only");
  expect_error("jump " + fifo + "\n", "jump: jump file '.*' is a pipe \\(FIFO\\)");
  expect_error("include /dev/zero\n", "include file '/dev/zero' is a character device");
  expect_error("jump /dev/null\n", "jump file '/dev/null' is a character device");
}

TEST_F(DeckTest, AnErrorAboutA900KilobyteArgumentIsALineNotAMegabyte) {
  const std::string huge(900000, 'x');
  try {
    run("variable v equal " + huge + "\nprint ${v}\n");
    FAIL() << "expected an error";
  } catch (const polydem::Error& error) {
    const std::string message = error.what();
    EXPECT_LT(message.size(), 1000u) << message.substr(0, 400);
    EXPECT_NE(message.find("test.in:2: print: "), std::string::npos) << message.substr(0, 400);
    EXPECT_NE(message.find("(900000 characters)"), std::string::npos) << message.substr(0, 400);
  }
  expect_error(huge + " 1\n", "unknown command 'x{100}\\.\\.\\.x{97}' \\(900000 characters\\)");
}
