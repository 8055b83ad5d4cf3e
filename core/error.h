#pragma once
// Bad input (a file, a config field, a flag): the message names the file, the element or field,
// and what was expected. Every layer throws it; command-line tools catch it and exit with status 2.
#include <stdexcept>
#include <string>

namespace core {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

// "file:line: element: problem" (line <= 0: "file: element: problem"; empty element: left out)
std::string WhereWhat(const std::string& file, int line, const std::string& element,
                      const std::string& problem);
// an InputError with that message
[[noreturn]] void FailAt(const std::string& file, int line, const std::string& element,
                         const std::string& problem);

}  // namespace core
