#pragma once
// What every table file an experiment writes records about the run that made it, and the kick
// context settings as a JSON object (for headers and for rebuilding the context later).
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "learning/table_file.h"
#include "sim/kick_context.h"

namespace protocols {

learning::TableHeader MakeHeader(learning::TableKind kind, std::uint64_t seed,
                                 const nlohmann::json& config, const sim::KickContext& context,
                                 const std::string& command_line);
nlohmann::json ContextConfig(const sim::KickContextOptions& options);
sim::KickContextOptions ContextFromConfig(const learning::StrictObject& config);

}  // namespace protocols
