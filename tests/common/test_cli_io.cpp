// The shipsim commands' inputs and outputs through common/file.hpp, end to end (SHIPSIM_EXE): an --out that
// is a FIFO or device is refused and kept (kappa, hull, plot), a scene or CSV that is a FIFO or /dev/zero is
// refused at once naming the file (validate, kappa --csv), a scene over the 64 MiB cap is refused naming the
// limit, and a run folder owned by another user is refused. Every command runs under `timeout`: the old
// readers waited on a FIFO forever.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "test_support/cli.hpp"
#include "test_support/files.hpp"

namespace {

namespace fs = std::filesystem;
using shipsim_test::CliRun;

const fs::path kSource = SHIPSIM_SOURCE_DIR;

fs::path scratch(const std::string& name) { return shipsim_test::scratch_dir("cli_io_" + name); }

std::string q(const fs::path& path) { return shipsim_test::quoted(path); }

// "shipsim ARGUMENTS" with stderr merged, ended after 60 s (exit 124) if it blocks.
CliRun shipsim(const std::string& arguments) {
  return shipsim_test::run_command("timeout 60 '" + std::string(SHIPSIM_EXE) + "' " + arguments, true);
}

bool is_a_fifo(const fs::path& path) {
  struct stat info {};
  return ::lstat(path.c_str(), &info) == 0 && S_ISFIFO(info.st_mode);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

const std::string kFleet =
    " --csv " + q(kSource / "hydro/data/nasu_car_ferries.csv") + " --method nasu-ferry";

TEST(CliOutputs, KappaOutOntoAFifoIsRefused) {
  const auto dir = scratch("kappa");
  ASSERT_EQ(::mkfifo((dir / "fleet.csv").c_str(), 0600), 0);
  const CliRun r = shipsim("kappa" + kFleet + " --out " + q(dir / "fleet.csv"));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(
      contains(r.output, "fleet.csv: exists and is not a regular file (a FIFO): refusing to replace it"))
      << r.output;
  EXPECT_TRUE(is_a_fifo(dir / "fleet.csv"));
  // A regular file is written as before.
  const CliRun ok = shipsim("kappa" + kFleet + " --out " + q(dir / "fleet2.csv"));
  EXPECT_EQ(ok.exit_code, 0) << ok.output;
  EXPECT_TRUE(fs::is_regular_file(dir / "fleet2.csv"));
}

TEST(CliOutputs, HullOutOntoAFifoIsRefused) {
  const auto dir = scratch("hull");
  ASSERT_EQ(::mkfifo((dir / "tanker.obj").c_str(), 0600), 0);
  const CliRun r = shipsim("hull --form tanker --out " + q(dir / "tanker.obj"));
  EXPECT_NE(r.exit_code, 0) << r.output;
  EXPECT_NE(r.exit_code, 124) << "blocked on the FIFO";
  EXPECT_TRUE(contains(r.output, "tanker.obj: exists and is not a regular file (a FIFO)")) << r.output;
  EXPECT_TRUE(is_a_fifo(dir / "tanker.obj"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir), fs::directory_iterator()), 1)
      << "a temporary file left";
}

TEST(CliOutputs, PlotOutOntoAFifoIsRefused) {
  const auto dir = scratch("plot");
  const CliRun run =
      shipsim("run " + q(kSource / "scenes/nomoto_turning.yaml") + " --out " + q(dir / "run") + " --quiet");
  ASSERT_EQ(run.exit_code, 0) << run.output;
  ASSERT_EQ(::mkfifo((dir / "track.svg").c_str(), 0600), 0);
  const CliRun r = shipsim("plot " + q(dir / "run") + " --out " + q(dir / "track.svg") + " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "track.svg: exists and is not a regular file (a FIFO)")) << r.output;
  EXPECT_TRUE(is_a_fifo(dir / "track.svg"));
}

TEST(CliOutputs, RunIntoAFolderOfAnotherUserIsRefused) {
  if (::geteuid() != 0) GTEST_SKIP() << "needs root to give a folder to another user (chown)";
  const auto dir = scratch("owner");
  fs::create_directories(dir / "theirs");
  ASSERT_EQ(::chown((dir / "theirs").c_str(), 12345, 12345), 0);
  const CliRun r = shipsim("run " + q(kSource / "scenes/nomoto_turning.yaml") + " --out " +
                           q(dir / "theirs") + " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "belongs to user 12345")) << r.output;
  EXPECT_TRUE(fs::is_empty(dir / "theirs"));
}

TEST(CliOutputs, RunOntoAFullDiskNamesItAndLeavesNoPartialFile) {
  // The reported failure: a 1 MiB timeseries.csv.partial left behind and no word of a full disk.
  const auto dir = scratch("full");
  fs::create_directories(dir / "out");
  const shipsim_test::FullDisk disk(dir / "out");
  if (!disk.mounted())
    GTEST_SKIP()
        << "cannot mount a 64 KiB tmpfs here (needs root); tests/common/test_file.cpp injects ENOSPC";
  const CliRun r =
      shipsim("run " + q(kSource / "scenes/nomoto_turning.yaml") + " --out " + q(dir / "out") + " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_TRUE(contains(r.output, "timeseries.csv: cannot write: no space left on device")) << r.output;
  for (const auto& entry : fs::directory_iterator(dir / "out"))
    EXPECT_EQ(entry.path().string().find(".partial"), std::string::npos) << entry.path();
  EXPECT_FALSE(fs::exists(dir / "out" / "summary.json"));
}

TEST(CliInputs, SceneThatIsAFifoIsRefusedAtOnce) {
  const auto dir = scratch("scene_fifo");
  ASSERT_EQ(::mkfifo((dir / "scene.yaml").c_str(), 0600), 0);
  const CliRun r = shipsim("validate " + q(dir / "scene.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "scene.yaml")) << r.output;
  EXPECT_TRUE(contains(r.output, "not a regular file (a FIFO)")) << r.output;
}

TEST(CliInputs, SceneThatIsDevZeroIsRefused) {
  const CliRun r = shipsim("validate /dev/zero");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "/dev/zero")) << r.output;
  EXPECT_TRUE(contains(r.output, "not a regular file (a character device)")) << r.output;
}

TEST(CliInputs, SceneOverTheCapIsRefusedNamingIt) {
  const auto dir = scratch("scene_big");
  {
    std::ofstream out(dir / "big.yaml");
    out << "format: 1\n";
  }
  fs::resize_file(dir / "big.yaml", 64 * 1024 * 1024 + 1);  // sparse
  const CliRun r = shipsim("validate " + q(dir / "big.yaml"));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "67108865 bytes, over the limit of 67108864 bytes (64 MiB)")) << r.output;
}

TEST(CliInputs, CsvThatIsAFifoIsRefusedAtOnce) {
  const auto dir = scratch("csv_fifo");
  ASSERT_EQ(::mkfifo((dir / "fleet.csv").c_str(), 0600), 0);
  const CliRun r = shipsim("kappa --csv " + q(dir / "fleet.csv") + " --method nasu-ferry");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_TRUE(contains(r.output, "fleet.csv: not a regular file (a FIFO)")) << r.output;
}

}  // namespace
