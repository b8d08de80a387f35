#pragma once
// compare.html: one self-contained page in the style of report.html (inline CSS and SVG, no scripts,
// no network) with the comparison's tables and both score curves in one plot.

#include <string>

#include "compare_tables.h"
#include "run_comparison.h"

namespace si::cli {

std::string TableHtml(const Table& table);

std::string CompareHtml(const Comparison& c);

}  // namespace si::cli
