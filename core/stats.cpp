#include "core/stats.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace core {

Summary Summarize(const std::vector<double>& values) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  Summary s;
  s.n = static_cast<int>(values.size());
  if (values.empty()) {
    s.mean = s.sd = s.min = s.max = kNaN;
    return s;
  }
  double sum = 0.0;
  s.min = values[0];
  s.max = values[0];
  for (double v : values) {
    sum += v;
    // std::fmin/fmax would hide NaN; comparisons keep it visible through the mean
    if (v < s.min) s.min = v;
    if (v > s.max) s.max = v;
  }
  s.mean = sum / s.n;
  if (s.n < 2) {
    s.sd = kNaN;
    return s;
  }
  double ss = 0.0;
  for (double v : values) ss += (v - s.mean) * (v - s.mean);
  s.sd = std::sqrt(ss / (s.n - 1));
  return s;
}

namespace {
nlohmann::json NumberOrNull(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }
}  // namespace

void to_json(nlohmann::json& j, const Summary& s) {
  j = nlohmann::json{{"mean", NumberOrNull(s.mean)},
                     {"sd", NumberOrNull(s.sd)},
                     {"min", NumberOrNull(s.min)},
                     {"max", NumberOrNull(s.max)}};
}

nlohmann::json SummaryToJson(const Summary& s) {
  nlohmann::json j;
  to_json(j, s);
  return j;
}

std::array<double, 2> InPercent(const RateInterval& interval) {
  return {100.0 * interval.low, 100.0 * interval.high};
}

RateInterval WilsonInterval(int successes, int trials, double z) {
  if (trials <= 0) return {};
  const double n = trials, p = static_cast<double>(successes) / n, z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace core
