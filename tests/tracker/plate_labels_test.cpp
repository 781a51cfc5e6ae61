// Label readers, the sjtu4pt writer, the class map and the one-to-one matcher of tracker/eval.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tracker/core/strict_yaml.hpp"
#include "tracker/eval/detector_eval.hpp"
#include "tracker/eval/plate_matcher.hpp"
#include "tracker/eval/voc_labels.hpp"

namespace {

namespace fs = std::filesystem;
using tracker::eval::LabelError;
using tracker::eval::LabelledPlate;
using tracker::eval::PlateColor;

class LabelFiles : public testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() / ("plate_labels_test_" + std::to_string(::getpid()) + "_" +
                                     testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const std::string path = (dir_ / name).string();
    std::ofstream(path) << text;
    return path;
  }
  // The message of the LabelError that f throws ("" if none).
  template <class F>
  static std::string errorOf(F f) {
    try {
      f();
    } catch (const LabelError& e) {
      return e.what();
    }
    return "";
  }
  fs::path dir_;
};

const cv::Size kSize(1000, 500);

TEST_F(LabelFiles, Sjtu4ptRoundTripsThroughTheWriter) {
  const LabelledPlate a = tracker::eval::plateFromCorners(
      PlateColor::Red, 3, {{{100.5f, 200.f}, {101.f, 250.f}, {220.f, 251.f}, {219.5f, 199.f}}});
  const LabelledPlate b =
      tracker::eval::plateFromCorners(PlateColor::Purple, tracker::eval::kStickerBaseLarge,
                                      {{{10.f, 20.f}, {10.f, 40.f}, {90.f, 40.f}, {90.f, 20.f}}});
  const std::string path = (dir_ / "f.txt").string();
  tracker::eval::writeSjtu4pt(path, {a, b}, kSize);
  const auto read = tracker::eval::readSjtu4pt(path, kSize);
  ASSERT_EQ(read.size(), 2u);
  EXPECT_EQ(read[0].color, PlateColor::Red);
  EXPECT_EQ(read[0].sticker, 3);
  EXPECT_TRUE(read[0].isTarget());
  EXPECT_EQ(read[1].color, PlateColor::Purple);
  EXPECT_EQ(read[1].sticker, 8);
  EXPECT_FALSE(read[1].isTarget());  // purple and unlit plates are not targets
  for (int i = 0; i < 4; ++i) {
    // Six decimals of a 1000 px width: 0.001 px.
    EXPECT_NEAR(read[0].corners[i].x, a.corners[i].x, 1e-3);
    EXPECT_NEAR(read[0].corners[i].y, a.corners[i].y, 1e-3);
  }
  EXPECT_NEAR(read[0].box.x, 100.5, 1e-3);
  EXPECT_NEAR(read[0].box.height, 52.0, 1e-3);
  EXPECT_EQ(tracker::eval::formatSjtu4ptLine(a, kSize).rfind("12 0.100500 0.400000 ", 0), 0u);
}

TEST_F(LabelFiles, Sjtu4ptClassIsColourTimesNinePlusSticker) {
  PlateColor c{};
  int s = 0;
  tracker::eval::fromSjtu4ptClass(0, c, s);
  EXPECT_EQ(c, PlateColor::Blue);
  EXPECT_EQ(s, 0);
  tracker::eval::fromSjtu4ptClass(15, c, s);  // red outpost
  EXPECT_EQ(c, PlateColor::Red);
  EXPECT_EQ(s, tracker::eval::kStickerOutpost);
  tracker::eval::fromSjtu4ptClass(35, c, s);
  EXPECT_EQ(c, PlateColor::Purple);
  EXPECT_EQ(s, tracker::eval::kStickerBaseLarge);
  EXPECT_EQ(tracker::eval::toSjtu4ptClass(PlateColor::Unlit, 4), 22);
}

TEST_F(LabelFiles, BadSjtu4ptLinesNameFileLineAndExpectation) {
  const std::string short_line = write("a.txt", "4 0.1 0.2 0.1 0.3 0.2 0.3 0.2 0.2\n\n4 0.1 0.2\n");
  EXPECT_EQ(errorOf([&] { tracker::eval::readSjtu4pt(short_line, kSize); }),
            short_line + ":3: expected 9 fields (class x1 y1 x2 y2 x3 y3 x4 y4), got 3");
  const std::string bad_class = write("b.txt", "36 0.1 0.2 0.1 0.3 0.2 0.3 0.2 0.2\n");
  EXPECT_NE(errorOf([&] {
              tracker::eval::readSjtu4pt(bad_class, kSize);
            }).find(bad_class + ":1: field 1 (class): expected an integer in [0, 35]"),
            std::string::npos);
  const std::string bad_number = write("c.txt", "4 0.1 0.2 0.1 x 0.2 0.3 0.2 0.2\n");
  EXPECT_NE(errorOf([&] {
              tracker::eval::readSjtu4pt(bad_number, kSize);
            }).find(bad_number + ":1: field 5 (normalised y): expected a number"),
            std::string::npos);
  EXPECT_NE(errorOf([&] {
              tracker::eval::readSjtu4pt((dir_ / "none.txt").string(), kSize);
            }).find("expected a readable label file"),
            std::string::npos);
}

TEST_F(LabelFiles, PylabelClassesAreBlueThenRedByEight) {
  const std::string path = write("p.txt",
                                 "6 0.5 0.5 0.2 0.1 0.4 0.45 0.4 0.55 0.6 0.55 0.6 0.45\n"
                                 "11 0.5 0.5 0.2 0.1 0.4 0.45 0.4 0.55 0.6 0.55 0.6 0.45\n");
  const auto plates = tracker::eval::readPylabel(path, kSize);
  ASSERT_EQ(plates.size(), 2u);
  EXPECT_EQ(plates[0].color, PlateColor::Blue);
  EXPECT_EQ(plates[0].sticker, tracker::eval::kStickerOutpost);
  EXPECT_EQ(plates[1].color, PlateColor::Red);
  EXPECT_EQ(plates[1].sticker, 3);
  EXPECT_NEAR(plates[0].corners[1].x, 400, 1e-3);  // BL
  EXPECT_NEAR(plates[0].corners[1].y, 275, 1e-3);
  EXPECT_NEAR(plates[0].width(), 200, 1e-3);
  EXPECT_NEAR(plates[0].center().x, 500, 1e-3);
  const std::string bad =
      write("q.txt", "16 0.5 0.5 0.2 0.1 0.4 0.45 0.4 0.55 0.6 0.55 0.6 0.45\n");
  EXPECT_NE(errorOf([&] {
              tracker::eval::readPylabel(bad, kSize);
            }).find(bad + ":1: field 1 (class): expected an integer in [0, 15]"),
            std::string::npos);
}

TEST_F(LabelFiles, VocBoxesOfArmorObjectsAreThePlates) {
  const std::string xml = write("v.xml",
                                "<annotation>\n<object>\n<name>Robot_Red</name>\n"
                                "<bndbox><xmin>1</xmin><ymin>2</ymin><xmax>300</xmax>"
                                "<ymax>200</ymax></bndbox>\n</object>\n<object>\n"
                                "<name>armor_Red</name>\n<bndbox>\n<xmin>146</xmin>\n"
                                "<ymin>272</ymin>\n<xmax>180</xmax>\n<ymax>311</ymax>\n"
                                "</bndbox>\n</object>\n</annotation>\n");
  const auto plates = tracker::eval::readVoc(xml, {});
  ASSERT_EQ(plates.size(), 1u);
  EXPECT_FALSE(plates[0].has_corners);
  EXPECT_EQ(plates[0].color, PlateColor::Red);
  EXPECT_NEAR(plates[0].box.x, 146, 1e-6);
  EXPECT_NEAR(plates[0].box.width, 34, 1e-6);
  EXPECT_NEAR(plates[0].width(), 34, 1e-6);

  // A class map can call a robot a plate of a given colour and sticker, or drop a name.
  const std::string map_path = write("m.yaml",
                                     "Robot_Red: {color: blue, sticker: 2}\n"
                                     "armor_Red: ignore\n");
  const auto mapped = tracker::eval::readVoc(xml, tracker::eval::ClassMap::load(map_path));
  ASSERT_EQ(mapped.size(), 1u);
  EXPECT_EQ(mapped[0].color, PlateColor::Blue);
  EXPECT_EQ(mapped[0].sticker, 2);
  EXPECT_NEAR(mapped[0].box.width, 299, 1e-6);

  const std::string broken = write("w.xml",
                                   "<annotation>\n<object>\n<name>armor_Blue</name>\n"
                                   "<bndbox><xmin>1</xmin><ymin>2</ymin>"
                                   "<xmax>3</xmax></bndbox>\n</object>\n</annotation>\n");
  EXPECT_EQ(errorOf([&] { tracker::eval::readVoc(broken, {}); }),
            broken + ":4: expected a <ymax> element in this object");
}

TEST_F(LabelFiles, ClassMapRejectsUnknownKeysAndColours) {
  const std::string path = write("m.yaml", "armor: {colour: red}\n");
  try {
    tracker::eval::ClassMap::load(path);
    FAIL() << "no error";
  } catch (const tracker::ConfigError& e) {
    // The entry's path and the unknown key, with the allowed ones.
    EXPECT_EQ(e.keyPath().rfind("armor", 0), 0u) << e.what();
    EXPECT_NE(std::string(e.what()).find("colour"), std::string::npos) << e.what();
  }
  const std::string bad = write("n.yaml", "armor: {color: green}\n");
  EXPECT_THROW(tracker::eval::ClassMap::load(bad), tracker::ConfigError);
}

TEST_F(LabelFiles, IgnoreBoxesArePixelRectangles) {
  const auto boxes = tracker::eval::readIgnoreBoxes(write("i.ignore", "10 20 30 60\n"));
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0], cv::Rect2f(10, 20, 20, 40));
  EXPECT_TRUE(tracker::eval::readIgnoreBoxes((dir_ / "none.ignore").string()).empty());
  const std::string bad = write("j.ignore", "10 20 5 60\n");
  EXPECT_EQ(errorOf([&] { tracker::eval::readIgnoreBoxes(bad); }),
            bad + ":1: expected x1 > x0 and y1 > y0");
}

tracker::ArmorDetection detectionAt(float cx, float cy, float half_w = 50, float half_h = 20) {
  tracker::ArmorDetection d;
  d.keypoints = {{{cx - half_w, cy - half_h},
                  {cx - half_w, cy + half_h},
                  {cx + half_w, cy + half_h},
                  {cx + half_w, cy - half_h}}};
  return d;
}

TEST(PlateMatcher, OneToOneClosestFirstWithinHalfThePlateWidth) {
  // Plates 100 px wide: a detection counts within 50 px of the centre.
  const std::vector<LabelledPlate> labels = {
      tracker::eval::plateFromCorners(PlateColor::Blue, 1, detectionAt(200, 100).keypoints),
      tracker::eval::plateFromCorners(PlateColor::Blue, 2, detectionAt(500, 100).keypoints)};
  const std::vector<tracker::ArmorDetection> dets = {
      detectionAt(230, 100),  // near plate 0, but farther than the next one
      detectionAt(205, 103),  // plate 0
      detectionAt(549, 100),  // plate 1, just inside the radius
      detectionAt(800, 100)};
  const auto m = tracker::eval::matchPlates(labels, dets);
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0].label, 0);
  EXPECT_EQ(m[0].detection, 1);
  EXPECT_NEAR(m[0].center_distance_px, std::hypot(5.f, 3.f), 1e-4);
  EXPECT_EQ(m[1].label, 1);
  EXPECT_EQ(m[1].detection, 2);
  EXPECT_TRUE(tracker::eval::matchPlates(labels, {detectionAt(551, 100)}).empty());
  const auto e = tracker::eval::keypointErrorsPx(labels[0], dets[1]);
  for (double v : e) EXPECT_NEAR(v, std::hypot(5.0, 3.0), 1e-4);
}

TEST(Quantile, InterpolatesBetweenSortedValues) {
  EXPECT_FALSE(tracker::eval::quantile({}, 0.5).has_value());
  EXPECT_DOUBLE_EQ(*tracker::eval::quantile({3, 1, 2}, 0.5), 2.0);
  EXPECT_DOUBLE_EQ(*tracker::eval::quantile({4, 1, 2, 3}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(*tracker::eval::quantile({0, 10}, 0.9), 9.0);
}

}  // namespace
