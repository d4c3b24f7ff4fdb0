#pragma once
// Errors in scene and sweep files: every problem of a file is collected and reported at once, each naming
// file:line:column, the key path and what was expected.

#include <stdexcept>
#include <string>
#include <vector>

namespace scenes {

// One problem found in an input file. line and column are 1-based; 0 when the value has no position
// (a default, or a value set by a sweep axis).
struct Diagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  std::string key_path;  // e.g. "ship.draft_m" or "canal.sections[1].width_m"; empty for the whole file
  std::string message;   // what is wrong and what was expected

  // "file:line:column: key.path: message"
  std::string to_string() const;
};

// Thrown when a file has one or more errors; what() lists them all, one per line.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

// All diagnostics as text, one per line.
std::string format_diagnostics(const std::vector<Diagnostic>& diagnostics);

}  // namespace scenes
