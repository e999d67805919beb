#pragma once
// The shared state of one tactics file load and the helpers its parts use. The sections are
// read by params_file.cpp (`params:` and the top level), director.cpp (`director:`) and
// tuners.cpp (`tuners:`).
#include <libero/blackboard.hpp>
#include <libero/error.hpp>
#include <libero/params.hpp>

#include "params/tactics_data.hpp"

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

namespace libero::tactics_detail {

struct Reader {
  std::string path;
  BlackboardSchema& schema;
  ParamTable& params;
  Diagnostics& diag;
  TacticsData& data;
  std::vector<std::string> flagOrder;  // every flag of the director, in file order (read first)

  // yaml-cpp marks are 0-based; diagnostics are 1-based.
  SourceLocation at(const YAML::Node& n) const {
    return {path, n.Mark().line + 1, n.Mark().column + 1};
  }
  void error(const YAML::Node& n, std::string message, std::string hint = {}) const {
    diag.error(at(n), std::move(message), std::move(hint));
  }
  // Reports every key of `map` not in `known` (with did-you-mean); false if one was unknown.
  bool onlyKeys(const YAML::Node& map, const std::vector<std::string>& known,
                const char* what) const;
  // The parameter named by `key` or kNoParam after an "unknown parameter" error.
  ParamId param(const YAML::Node& key) const;

  // Compiles a condition. `flagLimit`: how many flags (in file order) it may read; a flag at or
  // after the limit is reported as defined below (the director reads only earlier flags).
  bool condition(const YAML::Node& n, Condition& out, std::size_t flagLimit, const char* owner);
  // Compiles a numeric setpoint expression.
  const Expression* number(const std::string& text, const SourceLocation& where);

 private:
  std::vector<ResolvedName> resolve(const ScriptNames& names, const std::string& text,
                                    const SourceLocation& where, std::size_t flagLimit, bool& ok);
  int flagIndex(const std::string& name) const;
  std::vector<std::string> candidates() const;
};

void readParamsSection(Reader& r, const YAML::Node& section);
void readDirector(Reader& r, const YAML::Node& section);
void readTuners(Reader& r, const YAML::Node& section);
// After every tuner was read: duplicate names, exclusive_with, override conflicts, merge order.
void checkTuners(Reader& r);

// "1.5" -> 1.5 etc.; true/false as bool: the text of a plain YAML scalar.
std::string scalarText(const YAML::Node& n);

}  // namespace libero::tactics_detail
