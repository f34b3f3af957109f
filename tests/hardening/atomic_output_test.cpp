// Outputs are written whole or not at all. A file-size limit (ulimit -f) stops
// the walk in the middle of writing motion.csv, the way a full disk or a kill would: the folder must
// still hold the previous walk's complete files under their names, never half of the new ones.
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "fuzzygait/motion/motion_csv.hpp"
#include "hardening/scratch_dir.hpp"

namespace fuzzygait::testing {
namespace {

TEST(AtomicOutput, AnInterruptedWalkLeavesThePreviousFilesWhole) {
  const ScratchDir dir("atomic");
  const auto out = dir / "walk";
  const auto first = run_cli_bounded("walk --steps 4 --out " + quoted(out));
  ASSERT_EQ(first.exit_code, 0) << first.err;
  std::map<std::string, std::string> before;
  for (const auto& entry : std::filesystem::directory_iterator(out))
    before[entry.path().filename().string()] = read_text(entry.path());
  ASSERT_LT(before.at("motion.csv").size(), 64u * 1024u);

  // 128 blocks of 512 bytes: the new motion.csv (30 steps, about 300 KB), the first file written, cannot
  // be written in full; the process is stopped by SIGXFSZ or sees its write fail.
  const auto interrupted = run_command("ulimit -f 128 && timeout 120 " + cli_path() +
                                       " walk --steps 30 --terrain slope:5 --out " + quoted(out));
  EXPECT_NE(interrupted.exit_code, 0) << "the walk was not interrupted; the test proves nothing";
  for (const auto& [name, bytes] : before)
    EXPECT_TRUE(read_text(out / name) == bytes) << name << " is no longer the previous walk's, whole";
  EXPECT_TRUE(motion::read_motion_csv(out / "motion.csv").ok());
}

}  // namespace
}  // namespace fuzzygait::testing
