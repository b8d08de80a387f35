#pragma once

namespace si::cli {

constexpr int kExitOk = 0;
constexpr int kExitInternalError = 1;  // a bug: an unexpected exception
constexpr int kExitBadInput = 2;       // a bad flag, value or file: one readable line on stderr

}  // namespace si::cli
