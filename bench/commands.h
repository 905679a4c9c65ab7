#pragma once
/// The planbench sub-commands.

namespace CLI {
class App;
}

namespace planbench::bench {

/// Adds every sub-command to the application; the chosen one runs from its parse callback.
void RegisterCommands(CLI::App* app);

/// `planbench movingai MAP SCEN --method M [--limit N]` (bench/movingai_command.cc).
void AddMovingAiCommand(CLI::App* app);

/// Exit status of the command that ran (0 done/solved, 1 not solved, 2 bad input).
int ExitCode();
/// Sets the exit status (for commands defined in their own files).
void SetExitCode(int code);

}  // namespace planbench::bench
