#pragma once
// What every table file written by a tool records about the run that made it.
#include <nlohmann/json.hpp>
#include <string>

#include "learning/table_file.h"
#include "sim/kick_batch.h"

namespace tools {

learning::TableHeader MakeHeader(learning::TableKind kind, std::uint64_t seed,
                                 const nlohmann::json& config, const sim::KickContext& context);
// the kick context settings as a JSON object, for headers and for rebuilding the context later
nlohmann::json ContextConfig(const sim::KickContextOptions& options);
sim::KickContextOptions ContextFromConfig(const learning::StrictObject& config);

}  // namespace tools
