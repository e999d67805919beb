#pragma once
// Small YAML helpers of the scenario reader: locations (yaml-cpp marks are 0-based, ours
// 1-based), typed scalars with errors that name the key, and unknown-key checks.
#include <libero/error.hpp>
#include <libero/types.hpp>

#include <yaml-cpp/yaml.h>

#include <optional>
#include <string>
#include <vector>

namespace libero::testing {

inline SourceLocation at(const std::string& file, const YAML::Node& n) {
  const YAML::Mark m = n.Mark();
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1, m.column + 1};
}

// Reports every key of `map` not in `allowed` (did-you-mean); false if there was one.
bool checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
               const std::string& file, const std::string& what, Diagnostics& diag);

std::optional<double> number(const YAML::Node& n, const std::string& file, const std::string& what,
                             Diagnostics& diag);
std::optional<bool> boolean(const YAML::Node& n, const std::string& file, const std::string& what,
                            Diagnostics& diag);
std::optional<std::string> text(const YAML::Node& n, const std::string& file,
                                const std::string& what, Diagnostics& diag);
// [x, y]
std::optional<Vec2> vec2(const YAML::Node& n, const std::string& file, const std::string& what,
                         Diagnostics& diag);
// [x, y, theta] (theta may be left out: 0)
std::optional<Pose2> pose(const YAML::Node& n, const std::string& file, const std::string& what,
                          Diagnostics& diag);
// A YAML value as the text parseLiteral reads: scalars verbatim, [x, y(, theta)] as "x;y(;theta)".
std::optional<std::string> literalText(const YAML::Node& n, ValueType* guess = nullptr);

}  // namespace libero::testing
