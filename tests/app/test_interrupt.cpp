// SIGTERM and SIGINT during `hdmm run`: the run stops within the sweep or while gnuplot
// draws the figures (the signal sent to the process group, as a terminal's Ctrl-C), the
// staging folder is removed, no result folder and no child process is left, one line says
// so, and the exit code is 128 + signal; a second signal stops it at once, and a gnuplot
// that hangs is killed at its timeout.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <optional>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "app/cli_runner.hpp"
#include "app/process.hpp"

namespace hdmm {
namespace {

using namespace test;  // cli_runner.hpp, process.hpp

// The reference study at a 250 Hz IK rate (3 payloads, one time series): well under a second
// of computing, then nine figures for gnuplot, a few seconds.
std::string figureStudy() {
  std::string text = shortReferenceStudy();
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"sample_rate_hz: 1000", "sample_rate_hz: 250"},
        {"output_rate_hz: 100 ", "output_rate_hz: 50 "}}) {
    const std::size_t at = text.find(from);
    if (at == std::string::npos) throw std::runtime_error("'" + from + "' not in the config");
    text.replace(at, from.size(), to);
  }
  return text;
}

// The study of the figures on 20001 payloads (0 to 2000 kg by 0.1 kg), one time series: many
// seconds of sweep however fast it gets, so the signal arrives while it runs.
std::string longStudy() {
  std::string text = figureStudy();
  const std::string grid = "payload_grid_kg: {from: 0, to: 200, step: 100}";
  text.replace(text.find(grid), grid.size(), "payload_grid_kg: {from: 0, to: 2000, step: 0.1}");
  return text;
}

// The staging folder of a run with this pid writing `out`.
fs::path stagingOf(const fs::path& out, pid_t pid) {
  std::string name = ".";  // appended piecewise: GCC 12 warns falsely (-Wrestrict) on "." + s
  name += out.filename().string();
  name += ".partial-" + std::to_string(pid);
  return out.parent_path() / name;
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
  writeFile(config, longStudy());
  Process run({"run", config.string(), "--out", out.string(), "--no-figures"}, dir.path());
  const fs::path staging = stagingOf(out, run.pid());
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
  // stderr: progress lines (not a terminal: a line per tenth), then the one-line message.
  const std::vector<std::string> err = lines(run.err());
  ASSERT_GE(err.size(), 2u) << run.err();
  for (std::size_t i = 0; i + 1 < err.size(); ++i)
    EXPECT_EQ(err[i].rfind("hdmm run: payload ", 0), 0u) << run.err();
  EXPECT_EQ(err.back(), "hdmm run: interrupted by " + name + ", no results written");
  EXPECT_EQ(run.out(), "");
}

TEST(Interrupt, SigtermInTheSweepExits143AndLeavesNothing) {
  interruptDuringTheSweep(SIGTERM, "SIGTERM");
}

TEST(Interrupt, SigintInTheSweepExits130AndLeavesNothing) {
  interruptDuringTheSweep(SIGINT, "SIGINT");
}

// gnuplot has been started in the staging folder (its log is created just before).
bool drawing(const fs::path& staging) {
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(staging, ec))
    if (e.path().string().ends_with(".gp.log")) return true;
  return false;
}

// Processes whose working folder is inside `dir`: the children of a run staged there (the
// folder may be deleted: the link then reads "... (deleted)"). Zombies have none.
std::vector<pid_t> processesIn(const fs::path& dir) {
  std::vector<pid_t> found;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator("/proc", ec)) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::error_code link_ec;
    const fs::path cwd = fs::read_symlink(e.path() / "cwd", link_ec);
    if (!link_ec && cwd.string().starts_with(dir.string() + "/")) found.push_back(std::stoi(name));
  }
  return found;
}

// No process left in `dir`, allowing 1 s for a killed grandchild to be gone.
bool noProcessesIn(const fs::path& dir) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  while (!processesIn(dir).empty()) {
    if (std::chrono::steady_clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

struct Outcome {
  std::optional<int> code;
  bool children_seen = false;  // gnuplot was running when the signal was sent
};

// Starts `hdmm run` in its own process group, waits until gnuplot draws, sleeps `delay`, then
// sends SIGINT to the group (and a second one `second` later, if given) and waits 5 s at most.
Outcome interruptWhileDrawing(const fs::path& dir, const fs::path& config, const fs::path& out,
                              std::chrono::milliseconds delay,
                              std::optional<std::chrono::milliseconds> second = std::nullopt) {
  Process run({"run", config.string(), "--out", out.string()}, dir, {.own_group = true, .env = {}});
  const fs::path staging = stagingOf(out, run.pid());
  Outcome o;
  if (!run.waitUntil([&] { return drawing(staging); }, std::chrono::seconds(300))) {
    ADD_FAILURE() << "the run never reached the figures: " << run.err();
    return o;
  }
  std::this_thread::sleep_for(delay);
  o.children_seen = !processesIn(dir).empty();
  run.signalGroup(SIGINT);
  if (second) {
    std::this_thread::sleep_for(*second);
    run.signalGroup(SIGINT);
  }
  o.code = run.wait(std::chrono::seconds(5));
  if (o.code == 130) {
    const std::vector<std::string> err = lines(run.err());
    EXPECT_NE(err.empty() ? std::string::npos : err.back().find("SIGINT"), std::string::npos)
        << run.err();
  }
  return o;
}

// Runs of the test below: 20, or 8 in the sanitizer build, where each run's study takes
// seconds before the figures are drawn (the same checks on fewer random times).
#if defined(__SANITIZE_ADDRESS__)
constexpr int kDrawingRuns = 8;
#else
constexpr int kDrawingRuns = 20;
#endif

// Ctrl-Cs at random times (fixed seed) while gnuplot draws: each run ends within 5 s of its
// signal, with exit 130 (or 0 when it had finished), no staging folder, no child left.
TEST(Interrupt, SigintsWhileDrawingTheFiguresEndCleanly) {
  TempDir dir;
  const fs::path config = dir.path() / "study.yaml";
  writeFile(config, figureStudy());
  std::mt19937 rng(20261217);
  std::uniform_int_distribution<int> delay_ms(0, 1000);
  int interrupted = 0, children_seen = 0;
  for (int run = 0; run < kDrawingRuns; ++run) {
    const fs::path out = dir.path() / ("results_" + std::to_string(run));
    const Outcome o =
        interruptWhileDrawing(dir.path(), config, out, std::chrono::milliseconds(delay_ms(rng)));
    ASSERT_TRUE(o.code) << "run " << run << ": still running 5 s after SIGINT";
    EXPECT_TRUE(*o.code == 130 || *o.code == 0) << "run " << run << ": exit " << *o.code;
    interrupted += *o.code == 130;
    children_seen += o.children_seen;
    EXPECT_EQ(fs::exists(out), *o.code == 0) << "run " << run;
    EXPECT_FALSE(stagingLeft(out)) << "run " << run;
    EXPECT_TRUE(noProcessesIn(dir.path())) << "run " << run << ": a child is left";
  }
  // The signals did land while gnuplot was drawing, in at least half of the runs.
  EXPECT_GE(2 * interrupted, kDrawingRuns);
  EXPECT_GE(2 * children_seen, kDrawingRuns);
}

// A second SIGINT soon after the first, while drawing: still exit 130, nothing left.
TEST(Interrupt, SecondSigintWhileDrawingLeavesNothing) {
  TempDir dir;
  const fs::path config = dir.path() / "study.yaml";
  writeFile(config, figureStudy());
  for (const int gap_ms : {1, 3, 10}) {
    const fs::path out = dir.path() / ("results_" + std::to_string(gap_ms));
    const Outcome o = interruptWhileDrawing(dir.path(), config, out, std::chrono::milliseconds(200),
                                            std::chrono::milliseconds(gap_ms));
    ASSERT_TRUE(o.code) << gap_ms << " ms: still running 5 s after the signals";
    EXPECT_EQ(*o.code, 130) << gap_ms << " ms";
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(stagingLeft(out)) << gap_ms << " ms";
    EXPECT_TRUE(noProcessesIn(dir.path())) << gap_ms << " ms: a child is left";
  }
}

// Two SIGINTs while the motion is solved (a step that does not poll for interrupts, some
// hundreds of ms at 1 kHz): the second exits at once from the signal thread, which removes
// the staging folder that the run had made before solving.
TEST(Interrupt, SecondSignalExitsAtOnceAndRemovesTheStagingFolder) {
  TempDir dir;
  const fs::path config = dir.path() / "study.yaml", out = dir.path() / "results";
  writeFile(config, shortReferenceStudy());
  Process run({"run", config.string(), "--out", out.string()}, dir.path(),
              {.own_group = true, .env = {}});
  const fs::path staging = stagingOf(out, run.pid());
  ASSERT_TRUE(run.waitUntil([&] { return fs::is_directory(staging); }, std::chrono::seconds(120)))
      << run.err();
  run.signalGroup(SIGINT);
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  run.signalGroup(SIGINT);
  const std::optional<int> code = run.wait(std::chrono::seconds(5));
  ASSERT_TRUE(code) << "still running 5 s after the second SIGINT";
  EXPECT_EQ(*code, 130) << run.err();
  EXPECT_NE(run.err().find("hdmm: SIGINT again, stopped at once, no results written"),
            std::string::npos)
      << run.err();
  EXPECT_FALSE(fs::exists(staging));
  EXPECT_FALSE(fs::exists(out));
}

// A gnuplot that never ends (a fake one first on PATH, sleeping in a child shell) is killed
// with its process group at the timeout (HDMM_CHILD_TIMEOUT_S=1): exit 4 and one error line,
// no staging folder, no process left; for `run` and for `emla-map`.
TEST(Interrupt, HungGnuplotHitsTheTimeout) {
  TempDir dir;
  const fs::path bin = dir.path() / "bin", config = dir.path() / "study.yaml";
  fs::create_directories(bin);
  writeFile(bin / "gnuplot", "#!/bin/sh\nsleep 600\n");
  fs::permissions(bin / "gnuplot", fs::perms::owner_all);
  writeFile(config, figureStudy());
  const char* path = std::getenv("PATH");
  const ProcessOptions options{
      .own_group = true,
      .env = {"PATH=" + bin.string() + ":" + (path ? path : "/usr/bin:/bin"),
              "HDMM_CHILD_TIMEOUT_S=1"}};
  const std::string fixture = std::string(HDMM_TEST_DATA_DIR) + "/emla/test_machine_emla.yaml";
  for (const std::string command : {"run", "emla-map"}) {
    const fs::path out = dir.path() / ("out_" + command);
    const std::vector<std::string> args =
        command == "run"
            ? std::vector<std::string>{"run", config.string(), "--out", out.string()}
            : std::vector<std::string>{"emla-map", fixture, "--out", out.string(), "--grid", "11"};
    Process p(args, dir.path(), options);
    const std::optional<int> code = p.wait(std::chrono::seconds(120));
    ASSERT_TRUE(code) << command << ": still running after 120 s";
    EXPECT_EQ(*code, 4) << command << ": " << p.err();
    int errors = 0;
    for (const std::string& line : lines(p.err())) {
      if (!line.starts_with("error: ")) continue;
      ++errors;
      EXPECT_NE(line.find("gnuplot did not finish "), std::string::npos) << line;
      EXPECT_NE(line.find(" within 1 s"), std::string::npos) << line;
    }
    EXPECT_EQ(errors, 1) << command << ": " << p.err();
    if (command == "emla-map") {
      EXPECT_EQ(lineCount(p.err()), 1) << p.err();
    }
    EXPECT_FALSE(fs::exists(out)) << command;
    EXPECT_FALSE(stagingLeft(out)) << command;
    EXPECT_TRUE(noProcessesIn(dir.path())) << command << ": a child is left";
  }
}

}  // namespace
}  // namespace hdmm
