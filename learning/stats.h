#pragma once
// Summary statistics for reports (Table II / III figures).
#include <vector>

#include <nlohmann/json.hpp>

namespace learning {

struct Summary {
  int n = 0;
  double mean = 0.0;  // NaN when n == 0
  double sd = 0.0;    // sample standard deviation (n - 1); NaN when n < 2
  double min = 0.0;   // NaN when n == 0
  double max = 0.0;   // NaN when n == 0
};

// two-pass mean and sample sd; non-finite values propagate
Summary Summarize(const std::vector<double>& values);

// {"mean","sd","min","max"}; undefined or non-finite fields are written as null
void to_json(nlohmann::json& j, const Summary& s);
nlohmann::json SummaryToJson(const Summary& s);

}  // namespace learning
