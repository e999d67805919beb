#pragma once
// What `libero check` does with the files it is given (docs/cli.md): the main behaviour is built
// as for a run, and every other top-level definition of those files is compiled too, so that a
// definition nothing calls yet, or a library of definitions without a main, is checked as well.
#include <libero/blackboard.hpp>
#include <libero/definition.hpp>
#include <libero/error.hpp>
#include <libero/params.hpp>
#include <libero/registry.hpp>

#include <cstddef>
#include <string>
#include <vector>

namespace libero {

// What a check compiled; meaningful when it found no problem.
struct CheckSummary {
  std::string main;             // the main behaviour's ID; empty for a library without a main
  std::size_t mainNodes = 0;    // the main behaviour's nodes, subtrees expanded (Program::nodes)
  std::size_t definitions = 0;  // top-level definitions compiled, whether the main reaches them
};

// Checks already-read documents: the main behaviour (`main`, else the documents' main tree or
// only definition) is built as buildProgram builds it, then every top-level definition of the
// documents read from `files` (the files named, not their includes) that it does not reach is
// compiled in a blackboard scope of its own, as if called with _autoremap. Several definitions
// without a main are a library, not an error. Every problem is added to `diag` once.
CheckSummary checkDefinitions(const Registry& registry, BlackboardSchema& schema,
                              ParamTable& params, const std::vector<Document>& documents,
                              const std::vector<std::string>& files, const std::string& main,
                              Diagnostics& diag);

}  // namespace libero
