// The value histogram under the TF editor (view/histogram.h).
#include <gtest/gtest.h>

#include "view/histogram.h"
#include "renderer/error.h"

namespace tcvol {
namespace {

TEST(Histogram, CountsEveryValueInItsBin) {
  const std::vector<float> v = {0.f, 0.1f, 0.24f, 0.25f, 0.5f, 0.99f, 1.f, -3.f, 7.f};
  const std::vector<double> h = valueHistogram(v, 4);
  ASSERT_EQ(h.size(), 4u);
  EXPECT_EQ(h[0], 4);  // 0, 0.1, 0.24 and the clamped -3
  EXPECT_EQ(h[1], 1);  // 0.25
  EXPECT_EQ(h[2], 1);  // 0.5
  EXPECT_EQ(h[3], 3);  // 0.99, 1 and the clamped 7
  EXPECT_THROW(valueHistogram(v, 0), Error);
}

}  // namespace
}  // namespace tcvol
