// The same study run twice gives the same files, byte for byte: summary.json, the CSVs, the
// figures (SVG, PNG, gnuplot scripts) and report.html. The one exception is the run's wall-
// clock time, which summary.json keeps in its top-level "run_time_s" and report.html in its
// "computed in ... s" note: those two values are blanked before comparing, nothing else.
#include <gtest/gtest.h>

#include <regex>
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

// The file with its wall-clock time blanked (summary.json, report.html), else as is.
std::string comparable(const fs::path& file) {
  const std::string text = readFile(file);
  const auto blank = [&](const std::regex& re, const std::string& by) {
    std::string out = std::regex_replace(text, re, by);
    // The field is there to blank, once: else the exception would hide nothing.
    EXPECT_NE(out, text) << file << ": no wall-clock time found";
    return out;
  };
  if (file.filename() == "summary.json")
    return blank(std::regex(R"("run_time_s": *[-+0-9.eE]+)"), R"("run_time_s": 0)");
  if (file.filename() == "report.html")
    return blank(std::regex(R"(computed in [0-9.]+&nbsp;s)"), "computed in 0&nbsp;s");
  return text;
}

TEST(ReproducibleOutputs, TwoRunsWriteTheSameBytes) {
  TempDir dir;
  const fs::path config = dir.path() / "study.yaml";
  writeFile(config, shortReferenceStudy());
  for (const char* out : {"a", "b"}) {
    const Result r =
        runHdmm("run " + quoted(config.string()) + " --out " + quoted((dir.path() / out).string()),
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
    const std::string x = comparable(a / n), y = comparable(b / n);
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
