#pragma once
// Each file tools/cmd_<name>.cpp registers one `kicklab <name>` subcommand. Tools stay thin: parse
// flags, call the libraries, print or write files.
#include <CLI/CLI.hpp>
#include <string>

namespace tools {

// the exit status a subcommand's callback sets (0 unless it says otherwise)
int& ExitStatus();
// the whole command line, recorded in every table file
const std::string& CommandLine();

void AddInspectCommand(CLI::App& app);
void AddSimulateCommand(CLI::App& app);
void AddBenchCommand(CLI::App& app);
void AddKickCommand(CLI::App& app);
void AddPhase1Command(CLI::App& app);
void AddPhase2Command(CLI::App& app);
void AddEvaluateCommand(CLI::App& app);
void AddRegressCommand(CLI::App& app);
void AddGoalieCommand(CLI::App& app);
void AddRenderCommand(CLI::App& app);
void AddTraceCommand(CLI::App& app);
void AddFidelityCommand(CLI::App& app);

}  // namespace tools
