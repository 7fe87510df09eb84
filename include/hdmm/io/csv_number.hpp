#pragma once
// One number as CSV text, the same in every output file: %.10g, "0" for -0, and an empty cell
// where the value is not finite, so that no "nan" or "inf" text that looks like a number ever
// reaches a file (docs/config.md: an empty cell is an undefined value).
#include <string>

namespace hdmm::io {

std::string csvNumber(double v);

}  // namespace hdmm::io
