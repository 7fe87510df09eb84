// The same study run twice, on one and on two threads, gives the same files, byte for byte:
// summary.json, the CSVs, the figures (SVG, PNG, gnuplot scripts) and report.html. No output
// holds a wall-clock time (the run time is printed on stdout only).
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "app/cli_runner.hpp"

namespace hdmm {
namespace {

using namespace test;  // cli_runner.hpp

std::set<std::string> files(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) names.insert(fs::relative(e.path(), dir).string());
  return names;
}

TEST(ReproducibleOutputs, TwoRunsWriteTheSameBytes) {
  TempDir dir;
  const fs::path config = dir.path() / "study.yaml";
  writeFile(config, shortReferenceStudy());
  for (const char* out : {"a", "b"}) {
    const Result r =
        runHdmm("run " + quoted(config.string()) + " --out " + quoted((dir.path() / out).string()) +
                    (out[0] == 'a' ? " --threads 1" : " --threads 2"),
                dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  const fs::path a = dir.path() / "a", b = dir.path() / "b";
  const std::set<std::string> names = files(a);
  ASSERT_EQ(names, files(b));
  // Every kind of output is compared.
  for (const char* f : {"summary.json", "sweep.csv", "timeseries_200kg.csv", "report.html"})
    EXPECT_TRUE(names.count(f)) << f;
  int svg = 0, png = 0;
  for (const std::string& n : names) {
    svg += n.ends_with(".svg");
    png += n.ends_with(".png");
  }
  EXPECT_GT(svg, 3);
  EXPECT_GT(png, 3);
  for (const std::string& n : names) {
    const std::string x = readFile(a / n), y = readFile(b / n);
    EXPECT_FALSE(x.empty()) << n;
    if (x == y) continue;
    std::size_t at = 0;
    while (at < x.size() && at < y.size() && x[at] == y[at]) ++at;
    ADD_FAILURE() << n << " differs at byte " << at << ": '" << x.substr(at, 60) << "' vs '"
                  << y.substr(at, 60) << "'";
  }
}

}  // namespace
}  // namespace hdmm
