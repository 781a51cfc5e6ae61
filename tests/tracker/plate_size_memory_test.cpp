// Plate size by class: fixed classes override the bars' spacing, voted classes turn large
// after large_after_frames frames with a large-looking plate and stay large, unclassified
// plates keep what their geometry says.
#include <gtest/gtest.h>

#include <vector>

#include "tracker/perception/plate_size_memory.hpp"

namespace {

using tracker::ArmorDetection;
using tracker::ArmorType;
using tracker::PlateSizeMemory;
using tracker::PlateSizeParams;

ArmorDetection plate(int number, ArmorType looks) {
  ArmorDetection d;
  d.number = number;
  d.type = looks;
  return d;
}

ArmorType sizedAs(PlateSizeMemory& memory, int number, ArmorType looks) {
  std::vector<ArmorDetection> frame{plate(number, looks)};
  memory.apply(frame);
  return frame[0].type;
}

TEST(PlateSizeMemory, FixedClassesIgnoreTheBarSpacing) {
  PlateSizeMemory memory{PlateSizeParams{}};
  EXPECT_EQ(sizedAs(memory, 1, ArmorType::Small), ArmorType::Large);  // a turned hero plate
  EXPECT_EQ(sizedAs(memory, tracker::kSentryClass, ArmorType::Large), ArmorType::Small);
  EXPECT_EQ(sizedAs(memory, 2, ArmorType::Large), ArmorType::Small);
  EXPECT_EQ(sizedAs(memory, tracker::kOutpostClass, ArmorType::Large), ArmorType::Small);
}

TEST(PlateSizeMemory, VotedClassTurnsLargeAfterEnoughFramesAndStays) {
  PlateSizeParams params;
  params.large_after_frames = 3;
  PlateSizeMemory memory{params};
  EXPECT_EQ(sizedAs(memory, 3, ArmorType::Small), ArmorType::Small);
  EXPECT_EQ(sizedAs(memory, 3, ArmorType::Large), ArmorType::Large);  // as it looks
  EXPECT_EQ(sizedAs(memory, 3, ArmorType::Large), ArmorType::Large);
  EXPECT_EQ(sizedAs(memory, 3, ArmorType::Small), ArmorType::Small);  // 2 votes: not yet
  EXPECT_EQ(sizedAs(memory, 3, ArmorType::Large), ArmorType::Large);
  for (int i = 0; i < 50; ++i) EXPECT_EQ(sizedAs(memory, 3, ArmorType::Small), ArmorType::Large);
  // The vote is per class: another infantry number has not been seen large.
  EXPECT_EQ(sizedAs(memory, 4, ArmorType::Small), ArmorType::Small);
}

TEST(PlateSizeMemory, OneFrameCountsOnceHoweverManyPlatesLookLarge) {
  PlateSizeParams params;
  params.large_after_frames = 2;
  PlateSizeMemory memory{params};
  std::vector<ArmorDetection> frame{plate(5, ArmorType::Large), plate(5, ArmorType::Large),
                                    plate(5, ArmorType::Small)};
  memory.apply(frame);
  EXPECT_EQ(frame[2].type, ArmorType::Small);
  EXPECT_EQ(sizedAs(memory, 5, ArmorType::Large), ArmorType::Large);
  EXPECT_EQ(sizedAs(memory, 5, ArmorType::Small), ArmorType::Large);
}

TEST(PlateSizeMemory, UnclassifiedPlatesKeepTheirGeometry) {
  PlateSizeMemory memory{PlateSizeParams{}};
  for (int i = 0; i < 10; ++i) EXPECT_EQ(sizedAs(memory, -1, ArmorType::Large), ArmorType::Large);
  EXPECT_EQ(sizedAs(memory, -1, ArmorType::Small), ArmorType::Small);
}

}  // namespace
