#pragma once
// Running the built shipsim (SHIPSIM_EXE) from a test, as a user runs it: its exit code and what it printed.

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace shipsim_test {

struct CliRun {
  int exit_code = -1;  // -1 when it did not exit normally (a signal)
  std::string output;  // stdout, and stderr when merged
};

// Runs a shell command line; stderr joins stdout only when merge_stderr (so JSON on stdout stays parseable).
inline CliRun run_command(const std::string& command_line, bool merge_stderr) {
  std::string line = command_line;
  line.append(merge_stderr ? " 2>&1" : " 2>/dev/null");
  CliRun run;
  FILE* pipe = popen(line.c_str(), "r");
  if (pipe == nullptr) return run;
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) run.output.append(buffer, count);
  const int status = pclose(pipe);
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

// Runs "shipsim ARGUMENTS".
inline CliRun run_shipsim(const std::string& arguments, bool merge_stderr = false) {
  std::string line = "'";
  line.append(SHIPSIM_EXE).append("' ").append(arguments);
  return run_command(line, merge_stderr);
}

}  // namespace shipsim_test
