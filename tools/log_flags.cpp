#include "tools/log_flags.h"

#include <filesystem>

#include "core/error.h"
#include "monitor/monitor_log.h"
#include "tools/cli_util.h"

namespace tools {

void AddLogFlags(CLI::App* cmd, LogFlags& f, const std::string& flag, const std::string& what) {
  cmd->add_option(flag, f.path, what + " as a SimSpark monitor log (RoboViz plays it; .gz: gzipped)");
  cmd->add_option("--log-step", f.step_s,
                  "seconds between logged states, a multiple of the 0.02 s cycle (default 0.02)");
}

int CheckLogFlags(const LogFlags& f, const std::string& flag, double cycle_s) {
  const int stride = monitor::LogStride("--log-step", f.step_s, cycle_s);
  if (f.path.empty()) return stride;
  std::error_code ec;
  if (std::filesystem::is_directory(f.path, ec))
    throw core::InputError(flag + ": '" + f.path + "': expected a file name, not a folder");
  RequireWritableFolder(flag, f.path);
  return stride;
}

}  // namespace tools
