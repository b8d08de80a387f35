#pragma once
// The CLI's exit codes, and the one way a command reports bad input.

#include <iostream>
#include <string>

namespace si::cli {

constexpr int kExitOk = 0;
constexpr int kExitInternalError = 1;  // a bug: an unexpected exception
constexpr int kExitBadInput = 2;       // a bad flag, value or file: one readable line on stderr

// Prints "swarm-inspect: <message>" on stderr; returns kExitBadInput.
inline int Fail(const std::string& message) {
  std::cerr << "swarm-inspect: " << message << "\n";
  return kExitBadInput;
}

}  // namespace si::cli
