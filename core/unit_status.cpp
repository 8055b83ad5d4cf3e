#include "core/unit_status.h"

#include <exception>
#include <stdexcept>

#include "core/error.h"

namespace core {

UnitReply RunUnitGuarded(const UnitWork& work, int unit) {
  const std::string prefix = "work unit " + std::to_string(unit) + " threw: ";
  try {
    return {UnitStatus::kOk, work(unit)};
  } catch (const InputError& e) {
    return {UnitStatus::kBadInput, e.what()};
  } catch (const std::exception& e) {
    return {UnitStatus::kFailed, prefix + e.what()};
  } catch (...) {
    return {UnitStatus::kFailed, prefix + "an exception not derived from std::exception"};
  }
}

void ThrowUnitError(const UnitReply& reply) {
  if (reply.status == UnitStatus::kBadInput) throw InputError(reply.bytes);
  throw std::runtime_error(reply.bytes);
}

}  // namespace core
