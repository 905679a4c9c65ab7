// planbench: the command line of the suite (CONTRACTS.md, "Command line").
#include <CLI/CLI.hpp>
#include <iostream>

#include "bench/commands.h"

#ifndef PLANBENCH_VERSION
#define PLANBENCH_VERSION "unknown"
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "planbench: sampling-based planners and learned agents on one collision model, budget and "
      "set of metrics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "planbench " PLANBENCH_VERSION, "print the version and exit");
  planbench::bench::RegisterCommands(&app);
  // `planbench help [COMMAND]`, since that is what a newcomer types first.
  std::string topic;
  auto* help = app.add_subcommand("help", "this usage, or one command's: planbench help COMMAND");
  help->add_option("COMMAND", topic, "a command");
  help->callback([&app, &topic] {
    if (topic.empty()) {
      // App::help() would print the help of the selected subcommand, this one.
      std::cout << app.get_formatter()->make_help(&app, "planbench", CLI::AppFormatMode::Normal);
      planbench::bench::SetExitCode(0);
      return;
    }
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      if (sub->get_name() == topic && topic != "help") {
        std::cout << sub->help("planbench");
        planbench::bench::SetExitCode(0);
        return;
      }
    }
    std::cerr << "planbench help: no command '" << topic << "' (planbench help lists them)\n";
    planbench::bench::SetExitCode(2);
  });
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;  // bad input, as for a bad scene
  }
  return planbench::bench::ExitCode();
}
