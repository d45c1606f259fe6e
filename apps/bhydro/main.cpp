// bhydro: the command line of bullet-hydro. Sub-commands live in cmd_*.cpp (docs/cli.md).
#include <iostream>
#include <map>
#include <string>

#include "bhydro/error.h"
#include "command_registry.h"

namespace bhydro::cli {

std::vector<Command>& registeredCommands() {
  static std::vector<Command> commands;
  return commands;
}

bool registerCommand(Command command) {
  registeredCommands().push_back(std::move(command));
  return true;
}

}  // namespace bhydro::cli

int main(int argc, char** argv) {
  CLI::App app{"bhydro: nonlinear wave forces on floating bodies for the Bullet physics engine"};
  app.require_subcommand(1);
  std::map<CLI::App*, bhydro::cli::CommandRunner> runners;
  for (auto& command : bhydro::cli::registeredCommands()) {
    CLI::App* sub = app.add_subcommand(command.name, command.summary);
    runners[sub] = command.setup(*sub);
  }
  // A first word that is neither a command nor an option: name it (CLI11 would only say that
  // a subcommand is required).
  if (argc > 1 && argv[1][0] != '-') {
    std::string known;
    bool found = false;
    for (const auto& command : bhydro::cli::registeredCommands()) {
      found = found || command.name == argv[1];
      known += (known.empty() ? "" : ", ") + command.name;
    }
    if (!found) {
      std::cerr << "bhydro: error: unknown command '" << argv[1] << "' (commands: " << known << ")\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto& [sub, run] : runners) {
      if (sub->parsed()) return run();
    }
  } catch (const bhydro::Error& e) {
    std::cerr << "bhydro: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "bhydro: error: " << e.what() << "\n";
    return 1;
  }
  return 1;
}
