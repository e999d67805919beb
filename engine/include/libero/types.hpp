#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace libero {

// Unaligned: an aligned Eigen::Vector2d made every Value (and so every blackboard slot) 48 bytes
// instead of 40, for vectorisation that two doubles do not need.
using Vec2 = Eigen::Matrix<double, 2, 1, Eigen::DontAlign>;

// A pose on the field: position in metres, heading in radians (counter-clockwise from +x).
struct Pose2 {
  double x = 0, y = 0, theta = 0;
  Vec2 position() const { return {x, y}; }
  bool operator==(const Pose2&) const = default;
};

// The value types a port, a blackboard slot or a parameter can have.
enum class ValueType : std::uint8_t { Any, Bool, Int, Double, String, Vec2, Pose2 };

// Any is the empty alternative: an entry that has not been written yet.
using Value = std::variant<std::monostate, bool, std::int64_t, double, std::string, Vec2, Pose2>;

std::string_view toString(ValueType t);
std::optional<ValueType> valueTypeFromString(std::string_view name);
ValueType typeOf(const Value& v);

// Parses a literal written in a file into a value of the given type. Accepted forms:
// bool: true/false/1/0 (and True/TRUE/False/FALSE); int: a whole decimal integer; double: a
// whole decimal number (inf/nan allowed); string: verbatim; Vec2: "x;y"; Pose2: "x;y;theta".
// Unlike BehaviorTree.CPP, the whole text must parse ("12abc" is an error, not 12).
std::optional<Value> parseLiteral(ValueType type, std::string_view text);

// Formats a value the way parseLiteral reads it back.
std::string formatValue(const Value& v);

template <class T>
constexpr ValueType valueTypeOf() {
  if constexpr (std::is_same_v<T, bool>)
    return ValueType::Bool;
  else if constexpr (std::is_same_v<T, std::int64_t>)
    return ValueType::Int;
  else if constexpr (std::is_same_v<T, double>)
    return ValueType::Double;
  else if constexpr (std::is_same_v<T, std::string>)
    return ValueType::String;
  else if constexpr (std::is_same_v<T, Vec2>)
    return ValueType::Vec2;
  else if constexpr (std::is_same_v<T, Pose2>)
    return ValueType::Pose2;
  else
    static_assert(sizeof(T) == 0, "not a Libero value type");
}

}  // namespace libero
