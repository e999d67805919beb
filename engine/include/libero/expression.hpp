#pragma once
#include <libero/error.hpp>
#include <libero/types.hpp>

#include <stdexcept>

namespace libero {

struct TickContext;

// A script failed at run time (an error raised, the instruction budget or memory limit hit,
// a result that is not a boolean). The node that ran it fails; the robot keeps running.
class ScriptError : public std::runtime_error {
 public:
  ScriptError(SourceLocation where, const std::string& message);
  const SourceLocation& where() const { return where_; }

 private:
  SourceLocation where_;
};

// A compiled condition, script or value expression. It is owned by the program that compiled
// it, resolved its names to blackboard slots and parameters when built, and is evaluated with
// the tick context of the robot that runs it.
class Expression {
 public:
  virtual ~Expression() = default;
  virtual bool test(TickContext& ctx) const = 0;      // as a condition (throws ScriptError)
  virtual void run(TickContext& ctx) const = 0;       // as a script with assignments
  virtual double number(TickContext& ctx) const = 0;  // as a numeric value (utilities, setpoints)
  virtual const SourceLocation& where() const = 0;
  virtual const std::string& source() const = 0;
};

}  // namespace libero
