#pragma once
// SI_CHECK: an always-on check for programmer errors (broken invariants, misuse of an API). It throws
// std::logic_error with the source location; it is never used for bad input, which is an Error value.

#include <stdexcept>
#include <string>

#define SI_CHECK(condition, message)                                                     \
  do {                                                                                   \
    if (!(condition)) {                                                                  \
      throw std::logic_error(std::string(__FILE__) + ":" + std::to_string(__LINE__) +    \
                             ": check failed: " #condition ": " + std::string(message)); \
    }                                                                                    \
  } while (false)
