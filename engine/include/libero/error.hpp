#pragma once
#include <stdexcept>
#include <string>
#include <vector>

namespace libero {

// Where a definition came from. line and column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
  std::string str() const;  // "file:line:col"
};

// One problem found while loading or building: where, what was expected, and a hint
// (for example "did you mean 'ApproachBall'?").
struct Diagnostic {
  SourceLocation where;
  std::string message;
  std::string hint;
  std::string str() const;  // "file:line:col: error: message (hint)"
};

// Collects every problem of one load, so that a user sees all of them at once.
class Diagnostics {
 public:
  void error(SourceLocation where, std::string message, std::string hint = {});
  void append(const Diagnostics& other);
  bool empty() const { return items_.empty(); }
  std::size_t size() const { return items_.size(); }
  const std::vector<Diagnostic>& items() const { return items_; }
  std::string str() const;  // one line per diagnostic

 private:
  std::vector<Diagnostic> items_;
};

// Thrown by the load and build APIs that return a whole result; carries every diagnostic.
class LoadError : public std::runtime_error {
 public:
  explicit LoadError(Diagnostics d);
  const Diagnostics& diagnostics() const { return diagnostics_; }

 private:
  Diagnostics diagnostics_;
};

// The closest candidate to a misspelt name, or empty when none is close enough.
std::string closestMatch(const std::string& name, const std::vector<std::string>& candidates);
// "did you mean 'X'?" or empty.
std::string didYouMean(const std::string& name, const std::vector<std::string>& candidates);

}  // namespace libero
