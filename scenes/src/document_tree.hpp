#pragma once
// The YAML side of a Document (private to the scenes library): the resolved tree and where each given value
// stood in the file. yaml-cpp stays out of the public headers.

#include <yaml-cpp/yaml.h>

#include <map>
#include <string>

#include "scenes/document.hpp"

namespace scenes {

struct DocumentTree {
  YAML::Node resolved;                      // defaults filled; keys in schema order
  std::map<std::string, YAML::Mark> marks;  // key path -> position of the given value (absent: a default)
};

// The YAML text of a node, block style.
std::string emit_yaml(const YAML::Node& node);

}  // namespace scenes
