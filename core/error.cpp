#include "core/error.h"

namespace core {

std::string WhereWhat(const std::string& file, int line, const std::string& element,
                      const std::string& problem) {
  // appended piece by piece: GCC 12 warns (-Wrestrict, falsely) on "literal" + std::string here
  std::string s = file;
  if (line > 0) s.append(":").append(std::to_string(line));
  if (!element.empty()) s.append(": ").append(element);
  return s.append(": ").append(problem);
}

void FailAt(const std::string& file, int line, const std::string& element,
            const std::string& problem) {
  throw InputError(WhereWhat(file, line, element, problem));
}

}  // namespace core
