// The speed-against-error front: the default front's order and its view dependence, the
// text format and its errors.
#include <cmath>
#include <sstream>

#include <gtest/gtest.h>

#include "lod/quality_front.h"
#include "renderer/error.h"

using namespace tcvol;

namespace {

std::vector<LevelInfo> levels(int n) {
  std::vector<LevelInfo> out;
  for (int l = 0; l < n; ++l) {
    LevelInfo li;
    li.spacingRatio = std::pow(1.25, l);
    li.l0 = li.spacingRatio;
    out.push_back(li);
  }
  return out;
}

TEST(QualityFront, DefaultFrontStartsAtTheFullQualityFrame) {
  QualityFront f = QualityFront::defaultFront(levels(6));
  ASSERT_EQ(f.candidates.size(), 6u * 4 * 9);
  const Candidate& best = f.candidates.front();
  EXPECT_EQ(best.level, 0);
  EXPECT_EQ(best.step, Settings().effectiveStep());
  EXPECT_EQ(best.downsample, 1);
  EXPECT_EQ(best.ert, Settings().ert);
  for (std::size_t i = 1; i < f.candidates.size(); ++i)
    EXPECT_LE(f.candidates[i - 1].expectedError, f.candidates[i].expectedError);
  EXPECT_FALSE(f.measured);
}

TEST(QualityFront, HeuristicGrowsWithEveryKnob) {
  Candidate c;
  const double e = QualityFront::heuristicError(c, 1, 0.5);
  Candidate d = c;
  d.downsample = 2;
  EXPECT_GT(QualityFront::heuristicError(d, 1, 0.5), e);
  d = c;
  d.step = 1;
  EXPECT_GT(QualityFront::heuristicError(d, 1, 0.5), e);
  EXPECT_GT(QualityFront::heuristicError(c, 1.25, 0.5), e);
}

TEST(QualityFront, SmallPixelsMakeImageSamplingCheaperInError) {
  // Zoomed out (a pixel covers 2 voxels) a coarser image costs more error than a coarser
  // level; zoomed in (a pixel is a tenth of a voxel) the opposite.
  auto pos = [](const QualityFront& f, int level, double ds) {
    for (std::size_t i = 0; i < f.candidates.size(); ++i)
      if (f.candidates[i].level == level && f.candidates[i].downsample == ds && f.candidates[i].step == Settings().effectiveStep()) return i;
    return f.candidates.size();
  };
  QualityFront f = QualityFront::defaultFront(levels(6));
  f.rank(levels(6), 2.0);
  EXPECT_LT(pos(f, 1, 1), pos(f, 0, 2));
  f.rank(levels(6), 0.1);
  EXPECT_GT(pos(f, 1, 1), pos(f, 0, 2));
}

TEST(QualityFront, MeasuredErrorsRankTheFront) {
  // Errors measured on a dataset where coarser levels are cheap in error and coarser image
  // sampling is dear: the ranking must follow the measurements, not the heuristic.
  QualityFront f = QualityFront::defaultFront(levels(6));
  f.errors.valid = true;
  f.errors.defaultStep = Settings().effectiveStep();
  f.errors.level = {{1, 0}, {1.5, 0.001}, {2.5, 0.002}};
  f.errors.image = {{0.5, 0}, {1.25, 0.05}, {3, 0.1}};
  f.errors.stepError = 0.02;
  f.rank(levels(6), 0.5);
  auto pos = [&](int level, double ds) {
    for (std::size_t i = 0; i < f.candidates.size(); ++i)
      if (f.candidates[i].level == level && f.candidates[i].downsample == ds && f.candidates[i].step == Settings().effectiveStep())
        return i;
    return f.candidates.size();
  };
  EXPECT_EQ(pos(0, 1), 0u);
  EXPECT_LT(pos(3, 1), pos(0, 1.5));
  Candidate c;
  c.step = f.errors.defaultStep;
  c.level = 2;
  EXPECT_NEAR(f.errors.eval(c, 1.5625, 0.5), 0.001 + 0.001 * 0.0625, 1e-9);  // interpolated in r
  c.level = 0;
  c.downsample = 2;  // pixel 1.0 voxel: between 0.5 (0) and 1.25 (0.05)
  EXPECT_NEAR(f.errors.eval(c, 1, 0.5), 0.05 * 0.5 / 0.75, 1e-9);
  c.downsample = 1;
  c.step = 2 * f.errors.defaultStep;
  EXPECT_NEAR(f.errors.eval(c, 1, 0.5), 0.02, 1e-12);
}

TEST(QualityFront, TextRoundTripKeepsTheOrder) {
  QualityFront f;
  f.measured = true;
  Candidate a;
  a.level = 2;
  a.step = 0.7;
  a.downsample = 1.5;
  a.expectedError = 0.01;
  Candidate b;
  b.level = 1;
  b.imageRegion = 5;
  b.colorThreshold = 0.02;
  b.expectedError = 0.02;
  f.candidates = {a, b};
  std::string path = ::testing::TempDir() + "front.txt";
  f.save(path);
  QualityFront g = QualityFront::load(path);
  ASSERT_EQ(g.candidates.size(), 2u);
  EXPECT_TRUE(g.measured);
  EXPECT_TRUE(g.candidates[0].sameSettings(a));
  EXPECT_TRUE(g.candidates[1].sameSettings(b));
  g.rank(levels(3), 0.5);  // a measured front keeps its order
  EXPECT_TRUE(g.candidates[0].sameSettings(a));
}

TEST(QualityFront, BadLinesNameTheLine) {
  std::istringstream bad("# comment\n0 0.5 0.98 1 1 0 0.1\n1 0.5 0.98 0.5 1 0 0.2\n");
  try {
    QualityFront::parse(bad, "f.txt");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("f.txt:3"), std::string::npos) << e.what();
  }
  std::istringstream shortLine("0 0.5 0.98\n");
  EXPECT_THROW(QualityFront::parse(shortLine, "s"), Error);
  std::istringstream empty("# nothing\n");
  EXPECT_THROW(QualityFront::parse(empty, "e"), Error);
  EXPECT_THROW(QualityFront::load("/nonexistent/front.txt"), Error);
}

}  // namespace
