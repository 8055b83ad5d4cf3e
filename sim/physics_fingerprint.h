#pragma once
// The physics fingerprint: a stable hash of everything that changes kick outcomes (world and contact
// specs, robot model contents, kick keyframes, goalie settings, time step, agent latency). Every table
// file records it; `kicklab regress` reports whether it changed.
#include <string>

#include "sim/kick_context.h"

namespace sim {

std::string PhysicsFingerprint(const KickContext& context);

}  // namespace sim
