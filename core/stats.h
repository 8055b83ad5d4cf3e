#pragma once
// Summary statistics for reports (Table II / III figures).
#include <array>
#include <vector>

#include <nlohmann/json.hpp>

namespace core {

struct Summary {
  int n = 0;
  double mean = 0.0;  // NaN when n == 0
  double sd = 0.0;    // sample standard deviation (n - 1); NaN when n < 2
  double min = 0.0;   // NaN when n == 0
  double max = 0.0;   // NaN when n == 0
};

// two-pass mean and sample sd; non-finite values propagate
Summary Summarize(const std::vector<double>& values);

// a success rate's uncertainty: the Wilson score interval of `successes` of `trials` (z = 1.96:
// 95 %), in [0, 1]; it stays inside [0, 1] and is not empty at 0 or all successes, unlike the
// normal approximation. trials == 0: {0, 1}, nothing known
struct RateInterval {
  double low = 0.0;
  double high = 1.0;
};
RateInterval WilsonInterval(int successes, int trials, double z = 1.96);
// [low, high] in percent, as the reports write rates
std::array<double, 2> InPercent(const RateInterval& interval);

// {"mean","sd","min","max"}; undefined or non-finite fields are written as null
void to_json(nlohmann::json& j, const Summary& s);
nlohmann::json SummaryToJson(const Summary& s);

}  // namespace core
