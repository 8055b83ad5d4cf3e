#pragma once
// robot_models' name for core::InputError (core/error.h), the error type of every layer.
#include "core/error.h"

namespace robot_models {
using InputError = core::InputError;
}  // namespace robot_models
