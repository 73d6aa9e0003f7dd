// A full disk mid-run (issue 7): the run stops with a message naming the file that could not
// be written and the error, exits 1, and leaves the checkpoint and the results written before
// intact, so a resume once there is space again completes the run. /dev/full stands in for
// the full disk: every write to it fails with ENOSPC, as on a full file system.
#include <gtest/gtest.h>
#include <unistd.h>

#include "run_helpers.h"

namespace icedem::test {
namespace fs = std::filesystem;

namespace {
const std::string kScene = source("tests/scenes/tiny-ship.toml");

bool have_dev_full() {
  return fs::exists("/dev/full");
}

void expect_no_part_files(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().extension(), ".part") << e.path();
}
}  // namespace

TEST(RunDiskFull, AFullDiskDuringAResumeStopsItNamingTheFileAndKeepsEverythingWrittenBefore) {
  if (!have_dev_full()) GTEST_SKIP() << "no /dev/full on this machine";
  const auto d = temp_dir("diskfull");
  const fs::path run = d / "run";
  ASSERT_EQ(icedem("run " + kScene + " --threads 1 --until 0.4 --out " + run.string()), 1);
  const std::string checkpoint = slurp(run / "checkpoint.bin"), forces = slurp(run / "forces.csv"),
                    summary = slurp(run / "summary.json");
  ASSERT_FALSE(checkpoint.empty());
  ASSERT_FALSE(forces.empty());
  // The energy rows of the resumed run go to a device that is always full: the first flush of
  // its 4 KiB buffer fails, as the resume writes the saved rows again (their 22 columns fill
  // it) or later in the run. Either way the run stops naming the file, exit 1.
  fs::create_symlink("/dev/full", run / "energy.csv.part");
  EXPECT_EQ(icedem("run --threads 1 --resume " + run.string(), (d / "log").string()), 1);
  const std::string log = slurp(d / "log");
  EXPECT_NE(log.find("energy.csv: write failed: No space left on device"), std::string::npos)
      << log;
  EXPECT_NE(log.find("the run stopped at t ="), std::string::npos) << log;
  EXPECT_NE(log.find("continue with: icedem run --resume"), std::string::npos) << log;
  // Nothing written before is lost or half-overwritten.
  EXPECT_EQ(slurp(run / "checkpoint.bin"), checkpoint);
  EXPECT_EQ(slurp(run / "forces.csv"), forces);
  EXPECT_EQ(slurp(run / "summary.json"), summary);
  expect_no_part_files(run);
  // With space again the resume completes from the intact checkpoint.
  ASSERT_EQ(icedem("run --threads 1 --resume " + run.string()), 0);
  EXPECT_NE(slurp(run / "summary.json").find("\"complete\": true"), std::string::npos);
  EXPECT_GT(slurp(run / "forces.csv").size(), forces.size());
  fs::remove_all(d);
}

TEST(RunDiskFull, ACheckpointThatCannotBeWrittenStopsTheRunAndLeavesNoCheckpointFile) {
  if (!have_dev_full()) GTEST_SKIP() << "no /dev/full on this machine";
  const auto d = temp_dir("diskfull-ck");
  const fs::path run = d / "run";
  fs::create_directories(run);
  fs::create_symlink("/dev/full", run / "checkpoint.bin.part");
  EXPECT_EQ(icedem("run " + kScene + " --threads 1 --set run.checkpoint_interval=0.2 --out " +
                       run.string(),
                   (d / "log").string()),
            1);
  const std::string log = slurp(d / "log");
  EXPECT_NE(log.find("checkpoint.bin: writing the checkpoint failed: No space left on device"),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("the run stopped at t = 0.2"), std::string::npos) << log;
  EXPECT_NE(log.find("no checkpoint was written"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(run / "checkpoint.bin"));
  EXPECT_FALSE(fs::exists(run / "forces.csv"));  // never a half-written result under its final name
  expect_no_part_files(run);
  fs::remove_all(d);
}

TEST(RunDiskFull, AnOutputFolderThatCannotBeMadeIsRefusedNamingIt) {
  // A folder below a regular file can never be created (this holds for root too, unlike a
  // read-only folder).
  const auto d = temp_dir("unwritable");
  { std::ofstream(d / "file") << "x"; }
  const std::string out = (d / "file" / "run").string();
  EXPECT_EQ(icedem("run " + kScene + " --threads 1 --out " + out, (d / "log").string()), 2);
  const std::string log = slurp(d / "log");
  EXPECT_NE(log.find(out + ": cannot create the output folder"), std::string::npos) << log;
  fs::remove_all(d);
}

}  // namespace icedem::test
