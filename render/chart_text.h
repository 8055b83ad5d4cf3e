#pragma once
// Numbers and titles as the charts and the kick pictures print them.
#include <string>

namespace render {

// v with exactly `decimals` digits after the point ("%.*f")
std::string FormatFixed(double v, int decimals);
// titles are upper case (the font draws lower case as upper case anyway)
std::string Upper(std::string text);

}  // namespace render
