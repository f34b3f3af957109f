// Determinism: the same command gives the same bytes, run after run, wherever
// it is run from; two characters stepped side by side move exactly as each does alone; and the reference
// walk's files match the SHA-256 committed in reference_walk.sha256. That file changes only on purpose:
// when the motion is meant to change, run scripts/update-reference-hash.sh and say so in the commit.
#include <gtest/gtest.h>

#include <bit>
#include <cstdint>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "fuzzygait/body/anthropometry.hpp"
#include "fuzzygait/gait/crowd.hpp"
#include "fuzzygait/gait/walk.hpp"
#include "fuzzygait/world/terrain_spec.hpp"
#include "hardening/scratch_dir.hpp"

namespace fuzzygait::testing {
namespace {

namespace fs = std::filesystem;

struct Reference {
  std::string arguments;                     // after `fuzzygait`, run from the source folder, without --out
  std::map<std::string, std::string> sha256; // file name -> hex digest
};

Reference read_reference() {
  std::istringstream in(read_text(source_dir() / "tests/hardening/reference_walk.sha256"));
  Reference reference;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#') continue;
    if (line.rfind("args: ", 0) == 0) {
      reference.arguments = line.substr(6);
      continue;
    }
    const auto space = line.find("  ");
    if (space != std::string::npos) reference.sha256[line.substr(space + 2)] = line.substr(0, space);
  }
  return reference;
}

CommandResult walk_into(const std::string& arguments, const fs::path& out, const fs::path& cwd) {
  return run_command("cd " + quoted(cwd) + " && timeout 300 " + cli_path() + " " + arguments + " --out " + quoted(out));
}

std::map<std::string, std::string> files_of(const fs::path& folder) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::directory_iterator(folder)) files[entry.path().filename().string()] = read_text(entry.path());
  return files;
}

std::string sha256_of(const fs::path& file) {
  const auto result = run_command("sha256sum " + quoted(file));
  EXPECT_EQ(result.exit_code, 0) << result.err;
  return result.out.substr(0, result.out.find(' '));
}

TEST(Determinism, SameCommandSameBytes) {
  const auto reference = read_reference();
  ASSERT_FALSE(reference.arguments.empty());
  const ScratchDir dir("determinism");
  const auto first = walk_into(reference.arguments, dir / "first", source_dir());
  ASSERT_EQ(first.exit_code, 0) << first.err;
  // Again, from another working folder, with a relative scene path made absolute.
  std::string elsewhere = reference.arguments;
  for (auto at = elsewhere.find("tests/"); at != std::string::npos; at = elsewhere.find("tests/", at + 1)) {
    elsewhere.insert(at, (source_dir() / "").string());
    at += (source_dir() / "").string().size();
  }
  const auto second = walk_into(elsewhere, dir / "second", dir.path());
  ASSERT_EQ(second.exit_code, 0) << second.err;
  const auto a = files_of(dir / "first");
  const auto b = files_of(dir / "second");
  ASSERT_GE(a.size(), 5u);
  ASSERT_EQ(a.size(), b.size());
  for (const auto& [name, bytes] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(bytes == b.at(name)) << name << " differs between two runs of the same command";
  }
}

TEST(Determinism, RandomStartPoseIsTheSameForTheSameSeed) {
  const ScratchDir dir("determinism_seed");
  const std::string arguments = "walk --start-pose random:12345 --steps 6";
  ASSERT_EQ(walk_into(arguments, dir / "a", dir.path()).exit_code, 0);
  ASSERT_EQ(walk_into(arguments, dir / "b", dir.path()).exit_code, 0);
  ASSERT_EQ(walk_into("walk --start-pose random:54321 --steps 6", dir / "c", dir.path()).exit_code, 0);
  EXPECT_TRUE(read_text(dir / "a/motion.csv") == read_text(dir / "b/motion.csv"));
  EXPECT_FALSE(read_text(dir / "a/motion.csv") == read_text(dir / "c/motion.csv")) << "the seed changes nothing";
}

TEST(Determinism, ReferenceWalkMatchesTheCommittedHash) {
  const auto reference = read_reference();
  ASSERT_FALSE(reference.sha256.empty());
  const ScratchDir dir("reference");
  const auto result = walk_into(reference.arguments, dir / "walk", source_dir());
  ASSERT_EQ(result.exit_code, 0) << result.err;
  for (const auto& [name, digest] : reference.sha256) {
    ASSERT_TRUE(fs::exists(dir / "walk" / name)) << name;
    EXPECT_EQ(sha256_of(dir / "walk" / name), digest)
        << name << " of the reference walk changed. If the motion is MEANT to change, run "
        << "scripts/update-reference-hash.sh and say so in the commit; otherwise something became "
        << "non-deterministic or changed the walk by accident.";
  }
}

// Every number of two frames, bit for bit.
bool identical(const motion::Frame& x, const motion::Frame& y) {
  const auto same = [](double p, double q) { return std::bit_cast<std::uint64_t>(p) == std::bit_cast<std::uint64_t>(q); };
  const auto same_point = [&](Vec2 p, Vec2 q) { return same(p.x, q.x) && same(p.y, q.y); };
  bool equal = same(x.time_s, y.time_s) && same_point(x.root, y.root) && same(x.trunk_pitch_deg, y.trunk_pitch_deg);
  for (std::size_t s = 0; s < 2; ++s) {
    const auto& l = x.legs[s];
    const auto& r = y.legs[s];
    equal = equal && same(l.hip_deg, r.hip_deg) && same(l.knee_deg, r.knee_deg) && same(l.ankle_deg, r.ankle_deg) &&
            same(l.ball_deg, r.ball_deg) && same_point(l.hip, r.hip) && same_point(l.knee, r.knee) &&
            same_point(l.ankle, r.ankle) && same_point(l.heel, r.heel) && same_point(l.ball, r.ball) &&
            same_point(l.toe, r.toe) && l.contact == r.contact;
  }
  return equal;
}

// Bit for bit: a character's frames do not depend on another character being stepped in between, with
// its own workspace, over the same shared gait and controllers (no hidden global state).
TEST(Determinism, InterleavedCharactersMoveAsEachAlone) {
  const auto scene = world::parse_terrain_spec("stairs:0.17:0.28:6");
  ASSERT_TRUE(scene.ok());
  const auto terrain = world::Terrain::build(scene.value());
  ASSERT_TRUE(terrain.ok());
  const auto controllers = gait::ControllerSet::load_builtin("default");
  ASSERT_TRUE(controllers.ok());
  gait::WalkSettings settings;
  settings.body = body::build_segments_from_height(1.75).value();
  const auto built = gait::Gait::build(settings, terrain.value(), controllers.value());
  ASSERT_TRUE(built.ok()) << to_string(built.errors());
  const auto& gait = built.value();

  const int steps = 4000;
  auto alone = gait.start({true, 7});
  auto alone_ws = controllers->make_workspace();
  std::vector<motion::Frame> alone_frames;
  for (int i = 0; i < steps; ++i) {
    gait.step(alone, alone_ws);
    if (i % 40 == 0) alone_frames.push_back(gait.frame(alone));
  }
  auto a = gait.start({true, 7});
  auto b = gait.start({true, 99});
  auto ws_a = controllers->make_workspace();
  auto ws_b = controllers->make_workspace();
  for (int i = 0; i < steps; ++i) {
    gait.step(b, ws_b);
    gait.step(a, ws_a);
    if (i % 40 == 0) {
      ASSERT_TRUE(identical(gait.frame(a), alone_frames[static_cast<std::size_t>(i / 40)])) << "step " << i;
    }
  }
  EXPECT_TRUE(identical(gait.frame(a), gait.frame(alone))) << "after " << steps << " steps";
  EXPECT_EQ(a.steps, alone.steps);
}

// A crowd's poses, frame after frame, as one byte string: what the crowd writes for the renderer.
std::string crowd_poses(const gait::Gait& gait, const std::vector<std::uint64_t>& seeds, unsigned threads, int frames) {
  gait::CrowdDescription description;
  description.gaits.push_back(gait);
  for (const auto seed : seeds) description.members.push_back({0, {true, seed}});
  auto crowd = gait::Crowd::build(std::move(description));
  EXPECT_TRUE(crowd.ok()) << to_string(crowd.errors());
  gait::CrowdThreads workers(threads);
  std::string bytes;
  for (int f = 0; f < frames; ++f) {
    crowd->step_frame(workers);
    const auto positions = crowd->positions_m();
    bytes.append(reinterpret_cast<const char*>(positions.data()), positions.size_bytes());
  }
  return bytes;
}

// The same characters give the same bytes whatever the crowd's thread count, and a character's bytes are
// the same in a crowd of seven as in a crowd of one.
TEST(Determinism, CrowdIsTheSameForAnyThreadCountAndSize) {
  const auto controllers = gait::ControllerSet::load_builtin("default");
  ASSERT_TRUE(controllers.ok());
  const world::Terrain flat;
  gait::WalkSettings settings;
  settings.body = body::build_segments_from_height(1.75).value();
  const auto built = gait::Gait::build(settings, flat, controllers.value());
  ASSERT_TRUE(built.ok()) << to_string(built.errors());
  const std::vector<std::uint64_t> seeds{1, 2, 3, 4, 5, 6, 7};
  const int frames = 240;
  const auto one_thread = crowd_poses(built.value(), seeds, 1, frames);
  EXPECT_TRUE(one_thread == crowd_poses(built.value(), seeds, 3, frames)) << "3 threads differ from 1";
  const std::size_t per_frame = one_thread.size() / frames;
  const std::size_t per_character = per_frame / seeds.size();
  const auto alone = crowd_poses(built.value(), {seeds[4]}, 1, frames);
  ASSERT_EQ(alone.size(), per_character * frames);
  for (int f = 0; f < frames; ++f) {
    const auto in_crowd = one_thread.substr(f * per_frame + 4 * per_character, per_character);
    ASSERT_TRUE(in_crowd == alone.substr(f * per_character, per_character)) << "frame " << f;
  }
}

}  // namespace
}  // namespace fuzzygait::testing
