// Small statistics for reporting results: a least-squares line through sweep results and
// the uncertainty of a time average whose samples are correlated.
#pragma once
#include <vector>

namespace icedem::analysis {

// y = intercept + slope x by ordinary least squares.
struct LinearFit {
  int n = 0;             // points used (finite x and y)
  double slope = 0;      // units of y per unit of x
  double intercept = 0;  // y at x = 0
  double r2 = 0;         // coefficient of determination, 1 - SS_res / SS_tot
  double slope_stderr =
      0;               // standard error of the slope, sqrt(SS_res / (n - 2) / Sxx); 0 for n = 2
  bool valid = false;  // n >= 2 and the x values are not all equal
};
LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y);

// Standard error of the mean of a correlated series by batch means: the series is cut into
// `batches` equal consecutive parts and the error is std(batch means) / sqrt(batches). It
// holds when each batch is longer than the correlation time (for ice resistance, the time
// to break one piece). NaN for fewer than 2 samples per batch.
double batch_mean_stderr(const std::vector<double>& values, int batches = 5);

}  // namespace icedem::analysis
