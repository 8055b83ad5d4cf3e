#pragma once
// How a work unit ended, the same for the local pool's workers and the MPI ranks: a status byte
// ahead of the result or the error message. RunUnitGuarded is the one place where a unit's
// exception becomes a status and a message, and ThrowUnitError the one place where they become an
// exception again, so RunUnits throws alike however the units were spread.
#include <cstdint>
#include <string>

#include "core/work_pool.h"

namespace core {

// sent as one byte
enum class UnitStatus : std::uint8_t {
  kOk = 0,
  kFailed = 1,    // any exception but InputError: std::runtime_error in the caller
  kBadInput = 2,  // core::InputError: rethrown as one, with its message
};

struct UnitReply {
  UnitStatus status = UnitStatus::kOk;
  std::string bytes;  // the result, or the error message
};

// runs work(unit); an InputError keeps its message, any other exception becomes
// "work unit N threw: <what>"
UnitReply RunUnitGuarded(const UnitWork& work, int unit);

// throws the error of a reply whose status is not kOk: InputError for kBadInput, else
// std::runtime_error, with the reply's message
[[noreturn]] void ThrowUnitError(const UnitReply& reply);

}  // namespace core
