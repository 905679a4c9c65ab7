// planbench: the command line of the suite (CONTRACTS.md, "Command line").
#include <CLI/CLI.hpp>
#include <iostream>

#include "bench/commands.h"

int main(int argc, char** argv) {
  CLI::App app{
      "planbench: sampling-based planners and learned agents on one collision model, budget and "
      "set of metrics"};
  app.require_subcommand(1);
  planbench::bench::RegisterCommands(&app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // bad input, as for a bad scene
  }
  return planbench::bench::ExitCode();
}
