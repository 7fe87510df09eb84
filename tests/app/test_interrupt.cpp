// SIGTERM and SIGINT during `hdmm run`: the run stops within the sweep, the staging folder is
// removed, no result folder appears, one line says so, and the exit code is 128 + signal.
#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "app/cli_runner.hpp"
#include "app/process.hpp"

namespace hdmm {
namespace {

using namespace test;  // cli_runner.hpp, process.hpp

// The reference study on 20001 payloads (0 to 2000 kg by 0.1 kg), one time series: many
// seconds of sweep however fast it gets, so the signal arrives while it runs.
std::string longStudy() {
  std::string text = shortReferenceStudy();
  const std::string grid = "payload_grid_kg: {from: 0, to: 200, step: 100}";
  text.replace(text.find(grid), grid.size(), "payload_grid_kg: {from: 0, to: 2000, step: 0.1}");
  return text;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  for (std::size_t end; (end = text.find('\n', start)) != std::string::npos; start = end + 1)
    out.push_back(text.substr(start, end - start));
  if (start < text.size()) out.push_back(text.substr(start));  // unterminated
  return out;
}

void interruptDuringTheSweep(int sig, const std::string& name) {
  TempDir dir;
  const fs::path config = dir.path() / "study.yaml", out = dir.path() / "results";
  const fs::path staging = out.string() + ".partial";
  writeFile(config, longStudy());
  Process run({"run", config.string(), "--out", out.string(), "--no-figures"}, dir.path());
  // In the sweep: its progress line is out and the staging folder exists (sanitizer builds
  // are slow to get there).
  const bool in_sweep =
      run.waitUntil([&] { return run.err().find("hdmm run: payload ") != std::string::npos; },
                    std::chrono::seconds(300));
  ASSERT_TRUE(in_sweep) << "the run ended or never reached the sweep: " << run.err();
  EXPECT_TRUE(fs::is_directory(staging));
  run.signal(sig);
  const std::optional<int> code = run.wait(std::chrono::seconds(60));
  ASSERT_TRUE(code) << "still running 60 s after " << name;
  EXPECT_EQ(*code, 128 + sig) << run.err();
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(staging));
  // Nothing else left behind either: the config and the two logs.
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path())) ++entries;
  EXPECT_EQ(entries, 3);
  // stderr: the progress line (closed), then the one-line message.
  const std::vector<std::string> err = lines(run.err());
  ASSERT_EQ(err.size(), 2u) << run.err();
  EXPECT_NE(err[0].find("hdmm run: payload "), std::string::npos) << run.err();
  EXPECT_EQ(err[1], "hdmm run: interrupted by " + name + ", no results written");
  EXPECT_EQ(run.out(), "");
}

TEST(Interrupt, SigtermInTheSweepExits143AndLeavesNothing) {
  interruptDuringTheSweep(SIGTERM, "SIGTERM");
}

TEST(Interrupt, SigintInTheSweepExits130AndLeavesNothing) {
  interruptDuringTheSweep(SIGINT, "SIGINT");
}

}  // namespace
}  // namespace hdmm
