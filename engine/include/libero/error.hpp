#pragma once
#include <iosfwd>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace libero {

// The name of a source file, shared by every location in it: copying one copies a pointer. A
// 10,000-node tree carries some 30,000 locations (every element, attribute and blackboard entry),
// and copying a path long enough to leave the small-string buffer cost an allocation each.
// Names are interned in a process-wide table that never shrinks: a process loads few distinct
// files, and a location may outlive the load that made it (in a diagnostic, a NodeInfo).
class FileName {
 public:
  FileName() = default;
  FileName(std::string_view name);  // NOLINT: implicit, a location is written {path, line, col}
  FileName(const std::string& name) : FileName(std::string_view(name)) {}  // NOLINT
  FileName(const char* name) : FileName(std::string_view(name)) {}         // NOLINT

  const std::string& str() const { return name_ ? *name_ : empty_; }
  operator const std::string&() const { return str(); }  // NOLINT: reads like the string it names
  bool empty() const { return str().empty(); }
  const char* c_str() const { return str().c_str(); }

  friend bool operator==(const FileName& a, std::string_view b) { return a.str() == b; }
  friend std::string operator+(const FileName& a, std::string_view b) {
    return a.str() + std::string(b);
  }
  friend std::string operator+(std::string_view a, const FileName& b) {
    return std::string(a) + b.str();
  }
  friend std::ostream& operator<<(std::ostream& out, const FileName& f);

 private:
  static const std::string empty_;
  const std::string* name_ = nullptr;  // into the intern table; null for ""
};

// Where a definition came from. line and column are 1-based; 0 means unknown.
struct SourceLocation {
  FileName file;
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
  // Appends the diagnostics of `other` that this list does not hold yet, each once: a mistake
  // in a file several builds read (an include, a team's options) is reported once.
  void appendOnce(const Diagnostics& other);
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
