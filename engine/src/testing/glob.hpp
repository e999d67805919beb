#pragma once
// Wildcards of scenario patterns: `*` matches any run of characters (slashes included, so
// "*/BallSearch" matches "Striker/Play/BallSearch"), `?` exactly one; everything else itself.
#include <string_view>

namespace libero::testing {

bool globMatch(std::string_view pattern, std::string_view text);
inline bool hasWildcard(std::string_view pattern) {
  return pattern.find_first_of("*?") != std::string_view::npos;
}

}  // namespace libero::testing
