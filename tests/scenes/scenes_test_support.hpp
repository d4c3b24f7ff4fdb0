#pragma once
// Helpers of the scenes tests: paths, running the shipsim executable, scratch folders.

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "test_support/cli.hpp"
#include "test_support/files.hpp"

namespace scenes_test {

inline std::filesystem::path source_dir() { return SHIPSIM_SOURCE_DIR; }
inline std::filesystem::path scene_path(const std::string& name) { return source_dir() / "scenes" / name; }
inline std::filesystem::path malformed_dir() { return source_dir() / "tests/scenes/malformed"; }

// A fresh folder under the system temporary directory, unique per test name.
inline std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("shipsim_test_scenes_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

using shipsim_test::read_file;
using shipsim_test::write_file;

using CommandResult = shipsim_test::CliRun;

// Runs "shipsim ARGS" (stderr discarded unless keep_stderr) and returns its exit code and stdout.
inline CommandResult shipsim(const std::string& arguments, bool keep_stderr = false) {
  return shipsim_test::run_shipsim(arguments, keep_stderr);
}

}  // namespace scenes_test
