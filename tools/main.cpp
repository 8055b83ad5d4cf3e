// kicklab: one binary, one subcommand per job (README.md lists them and their contracts).
#include <cstdio>
#include <exception>
#include <string>

#include "core/error.h"
#include "core/atomic_file.h"
#include "core/mpi_runner.h"
#include "tools/commands.h"

namespace tools {
int& ExitStatus() {
  static int status = 0;
  return status;
}
namespace {
std::string g_command_line;
}
const std::string& CommandLine() { return g_command_line; }
}  // namespace tools

namespace {
// under mpirun every rank runs the same command; only rank 0 prints and writes files
int Finish(int status) {
  if (status != 0 && core::MpiSize() > 1) core::AbortMpi(status);
  core::FinalizeMpi();
  return status;
}
}  // namespace

int main(int argc, char** argv) {
  core::InitMpiIfLaunched(&argc, &argv);
  if (!core::IsOutputRank()) {
    core::SetFileWritesEnabled(false);
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) return 1;
  }
  for (int i = 0; i < argc; ++i) tools::g_command_line += (i ? " " : "") + std::string(argv[i]);
  CLI::App app{"kicklab: a SimSpark-faithful Nao type-4 kick and scoring trainer"};
  app.require_subcommand(1);
  tools::AddInspectCommand(app);
  tools::AddSimulateCommand(app);
  tools::AddBenchCommand(app);
  tools::AddKickCommand(app);
  tools::AddPhase1Command(app);
  tools::AddPhase2Command(app);
  tools::AddEvaluateCommand(app);
  tools::AddRegressCommand(app);
  tools::AddGoalieCommand(app);
  tools::AddRenderCommand(app);
  tools::AddTraceCommand(app);
  tools::AddFidelityCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return Finish(app.exit(e));
  } catch (const CLI::CallForAllHelp& e) {
    return Finish(app.exit(e));
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "kicklab: error: %s\n", e.what());
    return Finish(2);
  } catch (const core::InputError& e) {
    std::fprintf(stderr, "kicklab: error: %s\n", e.what());
    return Finish(2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kicklab: failed: %s\n", e.what());
    return Finish(1);
  }
  return Finish(tools::ExitStatus());
}
