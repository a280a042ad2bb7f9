// The fuzz target's seed corpus, replayed without clang: every file of
// test/fuzz/corpus/ goes through LLVMFuzzerTestOneInput of fuzz_tracker_cycle.cpp, compiled here
// with gcc and PT_FUZZ_REPLAY (a finding throws instead of aborting). Checks that no input breaks
// the invariant (finite, limited commands; nothing thrown), and that the corpus reaches what it
// is for: tracking, every scan and odometry rejection of the fault table (docs/faults.md), and
// undeserializable input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "replay_stats.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

using namespace pioneer_tracking;

namespace {
std::vector<std::filesystem::path> corpus() {
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(PT_FUZZ_CORPUS))
    if (e.is_regular_file()) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}
}  // namespace

TEST(FuzzReplay, EveryCorpusFileKeepsTheInvariantAndTheCorpusCoversTheFaults) {
  const auto files = corpus();
  ASSERT_GE(files.size(), 30u);
  for (const auto& f : files) {
    std::ifstream in(f, std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                     std::istreambuf_iterator<char>());
    ASSERT_FALSE(bytes.empty()) << f;
    EXPECT_NO_THROW(LLVMFuzzerTestOneInput(bytes.data(), bytes.size())) << f;
  }
  const fuzz::ReplayStats& s = fuzz::replayStats();
  std::printf(
      "%zu inputs, %zu with an undeserializable message, %zu tracking steps, %zu scans and "
      "%zu odometry messages rejected\n",
      s.inputs, s.undeserializable, s.tracking_steps, s.scan_rejects.total(),
      s.odom_rejects.total());
  EXPECT_EQ(s.inputs, files.size());
  EXPECT_GE(s.undeserializable, 3u);  // claimed_2pow30_beams, claimed_huge_frame_id, truncated
  EXPECT_GT(s.tracking_steps, 100u);
  for (Reject r : {Reject::kEmptyScan, Reject::kBadAngles, Reject::kBadRangeLimits,
                   Reject::kBadIntensities, Reject::kTooManyBeams, Reject::kStampNotIncreasing})
    EXPECT_GT(s.scan_rejects.get(r), 0u) << "no seed's scan was rejected as " << toString(r);
  for (Reject r : {Reject::kNonFinite, Reject::kBadQuaternion, Reject::kImpossibleJump,
                   Reject::kStampNotIncreasing})
    EXPECT_GT(s.odom_rejects.get(r), 0u) << "no seed's odometry was rejected as " << toString(r);
}

TEST(FuzzReplay, TooShortAndEmptyInputsAreIgnored) {
  const uint8_t three[3] = {1, 2, 3};
  EXPECT_NO_THROW(LLVMFuzzerTestOneInput(three, 3));
  EXPECT_NO_THROW(LLVMFuzzerTestOneInput(nullptr, 0));
  const std::vector<uint8_t> zeros(64, 0);  // an empty scan header, then truncated odometry
  EXPECT_NO_THROW(LLVMFuzzerTestOneInput(zeros.data(), zeros.size()));
}
