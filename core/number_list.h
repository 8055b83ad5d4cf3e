#pragma once
// Strict parsing of "X,Y[,...]" lists of finite numbers (flags, block lists, config strings).
#include <string>
#include <vector>

namespace core {

// "1.5,-2" → {1.5, -2}; InputError naming `what` (a flag or field) unless exactly `count` finite
// numbers
std::vector<double> ParseNumberList(const std::string& what, const std::string& text, int count);

}  // namespace core
