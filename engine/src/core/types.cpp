#include <libero/types.hpp>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace libero {

std::string_view toString(ValueType t) {
  switch (t) {
    case ValueType::Any: return "any";
    case ValueType::Bool: return "bool";
    case ValueType::Int: return "int";
    case ValueType::Double: return "double";
    case ValueType::String: return "string";
    case ValueType::Vec2: return "vec2";
    case ValueType::Pose2: return "pose2";
  }
  return "?";
}

std::optional<ValueType> valueTypeFromString(std::string_view name) {
  for (ValueType t : {ValueType::Any, ValueType::Bool, ValueType::Int, ValueType::Double,
                      ValueType::String, ValueType::Vec2, ValueType::Pose2}) {
    if (toString(t) == name) return t;
  }
  // Names BehaviorTree.CPP and Groot2 write in TreeNodesModel port types.
  if (name == "std::string") return ValueType::String;
  if (name == "float" || name == "double") return ValueType::Double;
  if (name == "int" || name == "long" || name == "int64_t" || name == "unsigned int" ||
      name == "unsigned")
    return ValueType::Int;
  if (name == "BT::AnyTypeAllowed" || name == "BT::Any" || name.empty()) return ValueType::Any;
  return std::nullopt;
}

ValueType typeOf(const Value& v) {
  switch (v.index()) {
    case 1: return ValueType::Bool;
    case 2: return ValueType::Int;
    case 3: return ValueType::Double;
    case 4: return ValueType::String;
    case 5: return ValueType::Vec2;
    case 6: return ValueType::Pose2;
    default: return ValueType::Any;
  }
}

namespace {

std::optional<double> parseDouble(std::string_view text) {
  if (text.empty()) return std::nullopt;
  if (text == "inf" || text == "+inf") return HUGE_VAL;
  if (text == "-inf") return -HUGE_VAL;
  if (text == "nan") return std::nan("");
  double v = 0;
  auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

// Splits "a;b;c" into exactly n numbers.
template <std::size_t N>
std::optional<std::array<double, N>> parseNumbers(std::string_view text) {
  std::array<double, N> out{};
  std::size_t start = 0;
  for (std::size_t i = 0; i < N; ++i) {
    std::size_t end = text.find(';', start);
    if ((end == std::string_view::npos) != (i == N - 1)) return std::nullopt;
    std::string_view part =
        text.substr(start, end == std::string_view::npos ? text.npos : end - start);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    auto v = parseDouble(part);
    if (!v) return std::nullopt;
    out[i] = *v;
    start = end + 1;
  }
  return out;
}

}  // namespace

std::optional<Value> parseLiteral(ValueType type, std::string_view text) {
  switch (type) {
    case ValueType::Any:
    case ValueType::String: return Value(std::string(text));
    case ValueType::Bool:
      if (text == "true" || text == "True" || text == "TRUE" || text == "1") return Value(true);
      if (text == "false" || text == "False" || text == "FALSE" || text == "0") return Value(false);
      return std::nullopt;
    case ValueType::Int: {
      std::int64_t v = 0;
      auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
      if (text.empty() || ec != std::errc() || end != text.data() + text.size())
        return std::nullopt;
      return Value(v);
    }
    case ValueType::Double: {
      auto v = parseDouble(text);
      if (!v) return std::nullopt;
      return Value(*v);
    }
    case ValueType::Vec2: {
      auto v = parseNumbers<2>(text);
      if (!v) return std::nullopt;
      return Value(Vec2((*v)[0], (*v)[1]));
    }
    case ValueType::Pose2: {
      auto v = parseNumbers<3>(text);
      if (!v) return std::nullopt;
      return Value(Pose2{(*v)[0], (*v)[1], (*v)[2]});
    }
  }
  return std::nullopt;
}

namespace {
std::string formatDouble(double v) {
  char buf[64];
  // Shortest text that reads back to the same double.
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, end);
}
}  // namespace

std::string formatValue(const Value& v) {
  switch (v.index()) {
    case 1: return std::get<bool>(v) ? "true" : "false";
    case 2: return std::to_string(std::get<std::int64_t>(v));
    case 3: return formatDouble(std::get<double>(v));
    case 4: return std::get<std::string>(v);
    case 5: {
      const Vec2& p = std::get<Vec2>(v);
      return formatDouble(p.x()) + ";" + formatDouble(p.y());
    }
    case 6: {
      const Pose2& p = std::get<Pose2>(v);
      return formatDouble(p.x) + ";" + formatDouble(p.y) + ";" + formatDouble(p.theta);
    }
    default: return "";
  }
}

}  // namespace libero
