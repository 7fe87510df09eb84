// Where the outputs go is checked before any run: an existing result folder is kept unless
// --force, the folder must be creatable (its parent a writable folder), and the disk must
// have room for an estimate of the outputs. Otherwise one error line, exit 2 (exists) or 4
// (I/O), and nothing written.
#include <gtest/gtest.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "app/cli_runner.hpp"
#include "app/process.hpp"

namespace hdmm {
namespace {

using namespace test;  // cli_runner.hpp, process.hpp

const std::string kConfig = std::string(HDMM_CONFIG_DIR) + "/xs031.yaml";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("'" + from + "' not in the config");
  return text.replace(at, from.size(), to);
}

std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename());
  std::sort(names.begin(), names.end());
  return names;
}

// Every subcommand with its config and output folder.
std::vector<std::vector<std::string>> everyCommand(const std::string& study, const fs::path& out) {
  const std::string fixture = std::string(HDMM_TEST_DATA_DIR) + "/emla/test_machine_emla.yaml";
  return {{"run", study, "--out", out.string(), "--no-figures"},
          {"kinematics", study, "--out", out.string()},
          {"emla", study, "--out", out.string()},
          {"emla-map", fixture, "--out", out.string()}};
}

TEST(SafeOutputs, RunKeepsAnExistingFolderUnlessForced) {
  TempDir dir;
  const fs::path config = dir.path() / "study.yaml", out = dir.path() / "results";
  writeFile(config, shortReferenceStudy());
  fs::create_directories(out);
  writeFile(out / "keep.txt", "mine");
  const std::string args =
      "run " + quoted(config.string()) + " --out " + quoted(out.string()) + " --no-figures";
  const Result r = runHdmm(args, dir.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(lineCount(r.err), 1) << r.err;
  EXPECT_NE(r.err.find("--force"), std::string::npos) << r.err;
  EXPECT_EQ(entries(out), std::vector<std::string>{"keep.txt"});
  EXPECT_EQ(readFile(out / "keep.txt"), "mine");
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
  // --force replaces the folder, whole.
  const Result forced = runHdmm(args + " --force", dir.path());
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_FALSE(fs::exists(out / "keep.txt"));
  EXPECT_TRUE(fs::exists(out / "summary.json"));
  EXPECT_FALSE(fs::exists(out.string() + ".partial"));
}

// The output folder's parent is a file: exit 4 before the run, naming it, nothing written.
TEST(SafeOutputs, UnusableParentExits4BeforeTheRun) {
  TempDir dir;
  const fs::path study = dir.path() / "study.yaml", file = dir.path() / "file.txt";
  writeFile(study, shortReferenceStudy());
  writeFile(file, "not a folder");
  for (const auto& args : everyCommand(study.string(), file / "results")) {
    Process p(args, dir.path());
    const std::optional<int> code = p.wait(std::chrono::seconds(120));
    ASSERT_TRUE(code) << args[0];
    EXPECT_EQ(*code, 4) << args[0] << ": " << p.err();
    EXPECT_EQ(lineCount(p.err()), 1) << args[0] << ": " << p.err();
    EXPECT_NE(p.err().find(file.string() + " is not a folder"), std::string::npos)
        << args[0] << ": " << p.err();
    EXPECT_EQ(p.out(), "") << args[0];  // before the run: no summary printed
    EXPECT_EQ(readFile(file), "not a folder");
    EXPECT_EQ(entries(dir.path()),
              (std::vector<std::string>{"file.txt", "stderr.txt", "stdout.txt", "study.yaml"}))
        << args[0];
  }
}

// A read-only folder (not for root, who may write anyway): exit 4, nothing written.
TEST(SafeOutputs, ReadOnlyParentExits4) {
  TempDir dir;
  const fs::path study = dir.path() / "study.yaml", locked = dir.path() / "locked";
  writeFile(study, shortReferenceStudy());
  fs::create_directories(locked);
  fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
  if (access(locked.c_str(), W_OK) == 0) {
    fs::permissions(locked, fs::perms::owner_all);
    GTEST_SKIP() << "running as root: a read-only folder is writable";
  }
  for (const auto& args : everyCommand(study.string(), locked / "results")) {
    Process p(args, dir.path());
    const std::optional<int> code = p.wait(std::chrono::seconds(120));
    ASSERT_TRUE(code) << args[0];
    EXPECT_EQ(*code, 4) << args[0] << ": " << p.err();
    EXPECT_EQ(lineCount(p.err()), 1) << args[0] << ": " << p.err();
    EXPECT_TRUE(entries(locked).empty()) << args[0];
  }
  fs::permissions(locked, fs::perms::owner_all);
}

// The longest duty cycle a config may ask for (1e7 samples: 1e4 s at 1 kHz), every sample
// kept for 1,000 payloads: the outputs would need about 14 TB. `hdmm run` refuses before
// solving the motion: exit 4, one line, nothing written. (kinematics and emla write one
// series each, a few GB at most within the sample limit, so they cannot be driven past a
// real disk here.)
TEST(SafeOutputs, NotEnoughDiskExits4BeforeTheRun) {
  TempDir dir;
  std::string text = shortReferenceStudy();
  text = replaced(text, "duration_s: 25.132741228718345", "duration_s: 1.0e4");
  text = replaced(text, "output_rate_hz: 100 ", "output_rate_hz: 1000 ");
  text = replaced(text, "payload_grid_kg: {from: 0, to: 200, step: 100}",
                  "payload_grid_kg: {from: 0, to: 999, step: 1}");
  std::string series = "series_payloads_kg: [0";
  for (int m = 1; m < 1000; ++m) series += ", " + std::to_string(m);
  text = replaced(text, "series_payloads_kg: [200]", series + "]");
  const fs::path study = dir.path() / "huge.yaml", out = dir.path() / "results";
  writeFile(study, text);
  struct statvfs info {};
  ASSERT_EQ(statvfs(dir.path().c_str(), &info), 0);
  const double free_bytes = static_cast<double>(info.f_bavail) * info.f_frsize;
  ASSERT_LT(free_bytes, 1e13) << "the test needs less than 10 TB free in " << dir.path();
  Process p(everyCommand(study.string(), out).front(), dir.path());
  const std::optional<int> code = p.wait(std::chrono::seconds(120));
  ASSERT_TRUE(code) << "run did not stop before the run";
  EXPECT_EQ(*code, 4) << p.err();
  EXPECT_EQ(lineCount(p.err()), 1) << p.err();
  EXPECT_NE(p.err().find("the outputs need about"), std::string::npos) << p.err();
  EXPECT_NE(p.err().find("MB free in"), std::string::npos) << p.err();
  EXPECT_EQ(entries(dir.path()),
            (std::vector<std::string>{"huge.yaml", "stderr.txt", "stdout.txt"}));
}

}  // namespace
}  // namespace hdmm
