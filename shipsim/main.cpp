// shipsim: the ship-in-canal simulator's command line. Subcommands register themselves (command.hpp).

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "command.hpp"

namespace {

void print_help(std::ostream& out) {
  out << "usage: shipsim COMMAND [OPTIONS]\n\n"
         "A ship-in-canal simulator: manoeuvring, bank effect, roll, squat, collision and grounding "
         "checks.\n\n"
         "commands:\n";
  for (const auto& [name, command] : shipsim::commands()) {
    out << "  " << name << std::string(name.size() < 10 ? 10 - name.size() : 1, ' ') << command.summary
        << "\n";
  }
  out << "\n`shipsim COMMAND --help` describes one command. Exit codes: 0 ok, 1 event found (check), 2 "
         "invalid input or over a limit, 3 run failed, 130/143 interrupted (SIGINT/SIGTERM).\n";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    print_help(std::cerr);
    return shipsim::kExitUsage;
  }
  if (args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(std::cout);
    return shipsim::kExitOk;
  }
  const auto& registry = shipsim::commands();
  const auto it = registry.find(args[0]);
  if (it == registry.end()) {
    std::cerr << "shipsim: unknown command '" << args[0] << "' (see shipsim --help)\n";
    return shipsim::kExitUsage;
  }
  const shipsim::Command& command = it->second;
  std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& arg : rest) {
    if (arg == "--help" || arg == "-h") {
      std::cout << command.usage;
      return shipsim::kExitOk;
    }
  }
  try {
    return command.run(rest);
  } catch (const shipsim::UsageError& error) {
    std::cerr << "shipsim " << command.name << ": " << error.what() << "\n";
    return shipsim::kExitUsage;
  } catch (const std::exception& error) {
    std::cerr << "shipsim " << command.name << ": error: " << error.what() << "\n";
    return shipsim::kExitRuntimeError;
  }
}
