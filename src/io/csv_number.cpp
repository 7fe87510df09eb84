#include "hdmm/io/csv_number.hpp"

#include <array>
#include <cmath>
#include <cstdio>

namespace hdmm::io {

std::string csvNumber(double v) {
  if (!std::isfinite(v)) return "";
  if (v == 0) v = 0;  // no "-0"
  std::array<char, 32> b{};
  std::snprintf(b.data(), b.size(), "%.10g", v);
  return b.data();
}

}  // namespace hdmm::io
