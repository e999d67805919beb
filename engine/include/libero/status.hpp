#pragma once
#include <cstdint>
#include <string_view>

namespace libero {

// The result of a tick. Idle is a stored state only (never returned by a tick); Skipped is a
// return value only (never stored), as in BehaviorTree.CPP v4.
enum class Status : std::uint8_t { Idle, Running, Success, Failure, Skipped };

constexpr bool isCompleted(Status s) { return s == Status::Success || s == Status::Failure; }
constexpr bool isActive(Status s) { return s == Status::Running || isCompleted(s); }

constexpr std::string_view toString(Status s) {
  switch (s) {
    case Status::Idle: return "IDLE";
    case Status::Running: return "RUNNING";
    case Status::Success: return "SUCCESS";
    case Status::Failure: return "FAILURE";
    case Status::Skipped: return "SKIPPED";
  }
  return "?";
}

}  // namespace libero
