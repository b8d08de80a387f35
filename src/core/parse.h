#pragma once
// Strict text-to-number conversion for values read from files and flags: the whole text must be a
// finite number ("08.0" is 8; "8m", "", "nan" and "inf" are rejected).

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace si {

std::optional<double> ParseFiniteDouble(std::string_view text);
std::optional<long long> ParseInteger(std::string_view text);

// Splits "1,2, 3" (commas and/or whitespace) into finite numbers; nullopt if any item is not one.
std::optional<std::vector<double>> ParseNumberList(std::string_view text);

std::string_view Trim(std::string_view text);

}  // namespace si
