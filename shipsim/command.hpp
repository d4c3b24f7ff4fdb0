#pragma once
// The shipsim command line: each subcommand lives in its own cmd_*.cpp and registers itself here,
// so adding a subcommand never touches main.cpp.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace shipsim {

// Exit codes shared by every subcommand.
inline constexpr int kExitOk = 0;
inline constexpr int kExitEvent = 1;         // a run completed and found an event (shipsim check)
inline constexpr int kExitUsage = 2;         // bad arguments or invalid input
inline constexpr int kExitRuntimeError = 3;  // a run failed (I/O, numerical fault)
// run, check, sweep stopped by SIGINT or SIGTERM (outputs written whole, status "interrupted"): 128 + the
// signal's number, as a shell reports a process killed by it: 130 (SIGINT), 143 (SIGTERM). See interrupt.hpp.
inline constexpr int kExitSignalBase = 128;

struct Command {
  std::string name;
  std::string summary;  // one line for `shipsim --help`
  std::string usage;    // full text for `shipsim NAME --help`
  int (*run)(const std::vector<std::string>& args);
};

// Registers a subcommand; use from a namespace-scope initialiser in the command's own file.
bool register_command(Command command);
const std::map<std::string, Command>& commands();

// Thrown for a bad command line; main prints "shipsim NAME: message" and exits with kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses "--name value", "--name=value" and "--flag" options plus positional arguments.
// Every option must be declared; an undeclared one is a UsageError naming it.
class Args {
 public:
  // value_options take a value, flag_options do not.
  Args(const std::vector<std::string>& args, const std::vector<std::string>& value_options,
       const std::vector<std::string>& flag_options);

  bool flag(const std::string& name) const;
  bool has(const std::string& name) const { return values_.count(name) != 0; }
  std::optional<std::string> text(const std::string& name) const;
  std::string required_text(const std::string& name) const;
  // A finite number; a UsageError "option --L expects a number, got 'x'" otherwise.
  std::optional<double> number(const std::string& name) const;
  double required_number(const std::string& name) const;
  // A number that must also be > 0.
  double required_positive(const std::string& name) const;
  std::optional<double> positive(const std::string& name) const;
  const std::vector<std::string>& positional() const { return positional_; }

 private:
  std::map<std::string, std::string> values_;
  std::vector<std::string> flags_;
  std::vector<std::string> positional_;
};

}  // namespace shipsim
