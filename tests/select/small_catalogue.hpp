#pragma once
// The small test catalogue (tests/data/catalogue/small: 3 motors, 3 gearheads, 3 screws),
// loaded once per test binary.
#include <string>

#include "hdmm/io/catalogue_config.hpp"

namespace hdmm::test {

inline const selection::Catalogue& smallCatalogue() {
  static const selection::Catalogue c =
      io::loadCatalogue(std::string(HDMM_TEST_DATA_DIR) + "/catalogue/small");
  return c;
}

}  // namespace hdmm::test
