// The least-squares line and the batch-means error used to report sweeps (issue 4).
#include <gtest/gtest.h>

#include <cmath>

#include "analysis/statistics.h"

using namespace icedem::analysis;

TEST(AnalysisStatistics, LinearFitRecoversAnExactLine) {
  const LinearFit f = linear_fit({0.5, 0.6, 0.7, 0.8}, {10, 12, 14, 16});  // y = 20 x
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.n, 4);
  EXPECT_NEAR(f.slope, 20, 1e-12);
  EXPECT_NEAR(f.intercept, 0, 1e-9);  // x values are not exact in binary
  EXPECT_NEAR(f.r2, 1, 1e-12);
  EXPECT_NEAR(f.slope_stderr, 0, 1e-9);
}

TEST(AnalysisStatistics, LinearFitMatchesHandComputedValuesAndSkipsNaN) {
  // x = 1, 2, 3; y = 1, 3, 2: mean x 2, mean y 2, Sxx = 2, Sxy = 1, Syy = 2.
  // slope 0.5, intercept 1, SS_res = Syy - slope Sxy = 1.5, R^2 = 0.25,
  // stderr = sqrt(1.5 / 1 / 2) = 0.8660.
  const LinearFit f = linear_fit({1, 2, NAN, 3}, {1, 3, 7, 2});
  ASSERT_TRUE(f.valid);
  EXPECT_EQ(f.n, 3);
  EXPECT_NEAR(f.slope, 0.5, 1e-12);
  EXPECT_NEAR(f.intercept, 1.0, 1e-12);
  EXPECT_NEAR(f.r2, 0.25, 1e-12);
  EXPECT_NEAR(f.slope_stderr, std::sqrt(0.75), 1e-12);
}

TEST(AnalysisStatistics, LinearFitNeedsTwoDistinctX) {
  EXPECT_FALSE(linear_fit({1}, {2}).valid);
  EXPECT_FALSE(linear_fit({1, 1, 1}, {2, 3, 4}).valid);
}

TEST(AnalysisStatistics, BatchMeanErrorOfIndependentBatchesIsTheirSpreadOverRootN) {
  // Five batches of two samples with means 1..5: std of the means sqrt(2.5), error sqrt(2.5 / 5).
  const std::vector<double> v = {1, 1, 2, 2, 3, 3, 4, 4, 5, 5};
  EXPECT_NEAR(batch_mean_stderr(v, 5), std::sqrt(0.5), 1e-12);
  // A constant series has no error; too short a series has none to give.
  EXPECT_EQ(batch_mean_stderr(std::vector<double>(20, 3.0), 5), 0.0);
  EXPECT_TRUE(std::isnan(batch_mean_stderr({1, 2, 3}, 5)));
}

TEST(AnalysisStatistics, BatchMeanErrorSeesCorrelationThatTheNaiveErrorMisses) {
  // A slow square wave (period 40 samples) over 200 samples: neighbours are correlated, so the
  // naive std / sqrt(n) = 1 / sqrt(200) = 0.071 understates the error of the mean. Five
  // batches of 40 each hold one whole period: their means agree and the error is ~0.
  std::vector<double> v(200);
  for (size_t k = 0; k < v.size(); ++k) v[k] = (k / 20) % 2 ? 1.0 : -1.0;
  EXPECT_NEAR(batch_mean_stderr(v, 5), 0.0, 1e-12);
  // Batches of 100 with a period of 200 (one half-wave each way): means +1 and -1.
  std::vector<double> w(1000);
  for (size_t k = 0; k < w.size(); ++k) w[k] = (k / 100) % 2 ? 1.0 : -1.0;
  EXPECT_NEAR(batch_mean_stderr(w, 10), 1.0 / std::sqrt(10.0) * std::sqrt(10.0 / 9.0), 1e-12);
}
