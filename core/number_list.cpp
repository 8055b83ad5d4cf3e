#include "core/number_list.h"

#include <cmath>
#include <cstdlib>

#include "core/error.h"

namespace core {

std::vector<double> ParseNumberList(const std::string& what, const std::string& text, int count) {
  std::vector<double> values;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma == std::string::npos ? std::string::npos
                                                                           : comma - start);
    char* end = nullptr;
    const double v = std::strtod(item.c_str(), &end);
    if (item.empty() || *end != '\0' || !std::isfinite(v))
      throw InputError(what + ": '" + text + "': expected " + std::to_string(count) +
                       " finite numbers separated by commas");
    values.push_back(v);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (static_cast<int>(values.size()) != count)
    throw InputError(what + ": '" + text + "': expected " + std::to_string(count) +
                     " numbers, got " + std::to_string(values.size()));
  return values;
}

}  // namespace core
