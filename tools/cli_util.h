#pragma once
// Small helpers shared by the subcommands: strict parsing of "X,Y" lists and finite numbers.
#include <string>
#include <vector>

namespace tools {

// "1.5,-2" → {1.5, -2}; InputError naming the flag unless exactly `count` finite numbers
std::vector<double> ParseNumberList(const std::string& flag, const std::string& text, int count);
// InputError naming the flag unless v is finite (CLI11 accepts "nan" and "inf" as doubles)
double RequireFinite(const std::string& flag, double v);

}  // namespace tools

namespace tools {
// InputError naming the flag unless the folder that would hold `path` exists and is writable, so a
// long run does not fail at its very end
void RequireWritableFolder(const std::string& flag, const std::string& path);
}  // namespace tools
