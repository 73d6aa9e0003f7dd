#include "analysis/statistics.h"

#include <cmath>
#include <limits>

namespace icedem::analysis {

LinearFit linear_fit(const std::vector<double>& x, const std::vector<double>& y) {
  LinearFit f;
  double sx = 0, sy = 0;
  const size_t m = std::min(x.size(), y.size());
  for (size_t k = 0; k < m; ++k)
    if (std::isfinite(x[k]) && std::isfinite(y[k])) sx += x[k], sy += y[k], ++f.n;
  if (f.n < 2) return f;
  const double mx = sx / f.n, my = sy / f.n;
  double sxx = 0, sxy = 0, syy = 0;
  for (size_t k = 0; k < m; ++k)
    if (std::isfinite(x[k]) && std::isfinite(y[k])) {
      sxx += (x[k] - mx) * (x[k] - mx);
      sxy += (x[k] - mx) * (y[k] - my);
      syy += (y[k] - my) * (y[k] - my);
    }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  double ss_res = 0;  // from the residuals themselves: Syy - slope Sxy cancels badly
  for (size_t k = 0; k < m; ++k)
    if (std::isfinite(x[k]) && std::isfinite(y[k])) {
      const double r = y[k] - (f.intercept + f.slope * x[k]);
      ss_res += r * r;
    }
  f.r2 = syy > 0 ? 1 - ss_res / syy : 1;
  f.slope_stderr = f.n > 2 ? std::sqrt(ss_res / (f.n - 2) / sxx) : 0;
  f.valid = true;
  return f;
}

double batch_mean_stderr(const std::vector<double>& values, int batches) {
  const size_t n = values.size();
  if (batches < 2 || n < 2 * static_cast<size_t>(batches))
    return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> means(static_cast<size_t>(batches), 0.0);
  for (int b = 0; b < batches; ++b) {
    const size_t lo = n * static_cast<size_t>(b) / static_cast<size_t>(batches);
    const size_t hi = n * static_cast<size_t>(b + 1) / static_cast<size_t>(batches);
    double s = 0;
    for (size_t k = lo; k < hi; ++k) s += values[k];
    means[static_cast<size_t>(b)] = s / static_cast<double>(hi - lo);
  }
  double mean = 0;
  for (double v : means) mean += v;
  mean /= batches;
  double var = 0;
  for (double v : means) var += (v - mean) * (v - mean);
  var /= (batches - 1);
  return std::sqrt(var / batches);
}

}  // namespace icedem::analysis
