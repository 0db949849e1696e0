#pragma once
// Errors in polydem are exceptions. The library throws polydem::Error with a message that
// says what is wrong; the interpreter adds the deck file, line and command; main() prints
//   ERROR: deck.in:12: shear: unknown keyword 'strian'
// and exits non-zero. Nothing in the library calls exit().
#include <stdexcept>
#include <string>

namespace polydem {

class Error : public std::runtime_error {
public:
  explicit Error(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace polydem
