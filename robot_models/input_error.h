#pragma once
// Bad input (a file, a config field, a flag): the message names the file, the element or field,
// and what was expected. Command-line tools catch it and exit with status 2.
#include <stdexcept>
#include <string>

namespace robot_models {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace robot_models
