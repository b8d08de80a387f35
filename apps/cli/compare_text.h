#pragma once
// A comparison as the text `compare` prints: its tables in aligned columns (docs/compare.md).

#include <string>

#include "compare_tables.h"
#include "run_comparison.h"

namespace si::cli {

// The table's header and rows, each line indented by two spaces, columns two spaces apart, no
// trailing blanks.
std::string TableText(const Table& table);

std::string CompareText(const Comparison& c);

}  // namespace si::cli
