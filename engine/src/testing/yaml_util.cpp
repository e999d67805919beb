#include "testing/yaml_util.hpp"

#include <algorithm>

namespace libero::testing {

bool checkKeys(const YAML::Node& map, const std::vector<std::string>& allowed,
               const std::string& file, const std::string& what, Diagnostics& diag) {
  bool ok = true;
  for (const auto& kv : map) {
    const std::string key = kv.first.Scalar();
    if (std::find(allowed.begin(), allowed.end(), key) != allowed.end()) continue;
    std::string hint = didYouMean(key, allowed);
    if (hint.empty()) {
      hint = "expected one of:";
      for (const auto& a : allowed) hint += " " + a;
    }
    diag.error(at(file, kv.first), "unknown key '" + key + "' in " + what, hint);
    ok = false;
  }
  return ok;
}

std::optional<double> number(const YAML::Node& n, const std::string& file, const std::string& what,
                             Diagnostics& diag) {
  if (n.IsScalar())
    if (auto v = parseLiteral(ValueType::Double, n.Scalar())) return std::get<double>(*v);
  diag.error(at(file, n), what + " must be a number",
             n.IsScalar() ? "got '" + n.Scalar() + "'" : std::string());
  return std::nullopt;
}

std::optional<bool> boolean(const YAML::Node& n, const std::string& file, const std::string& what,
                            Diagnostics& diag) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (s == "true" || s == "True" || s == "yes") return true;
    if (s == "false" || s == "False" || s == "no") return false;
  }
  diag.error(at(file, n), what + " must be true or false",
             n.IsScalar() ? "got '" + n.Scalar() + "'" : std::string());
  return std::nullopt;
}

std::optional<std::string> text(const YAML::Node& n, const std::string& file,
                                const std::string& what, Diagnostics& diag) {
  if (n.IsScalar()) return n.Scalar();
  diag.error(at(file, n), what + " must be a text");
  return std::nullopt;
}

namespace {
std::optional<std::vector<double>> numbers(const YAML::Node& n, std::size_t lo, std::size_t hi) {
  if (!n.IsSequence() || n.size() < lo || n.size() > hi) return std::nullopt;
  std::vector<double> out;
  for (const auto& e : n) {
    if (!e.IsScalar()) return std::nullopt;
    auto v = parseLiteral(ValueType::Double, e.Scalar());
    if (!v) return std::nullopt;
    out.push_back(std::get<double>(*v));
  }
  return out;
}
}  // namespace

std::optional<Vec2> vec2(const YAML::Node& n, const std::string& file, const std::string& what,
                         Diagnostics& diag) {
  if (auto v = numbers(n, 2, 2)) return Vec2{(*v)[0], (*v)[1]};
  diag.error(at(file, n), what + " must be [x, y] in metres");
  return std::nullopt;
}

std::optional<Pose2> pose(const YAML::Node& n, const std::string& file, const std::string& what,
                          Diagnostics& diag) {
  if (auto v = numbers(n, 2, 3)) return Pose2{(*v)[0], (*v)[1], v->size() == 3 ? (*v)[2] : 0.0};
  diag.error(at(file, n), what + " must be [x, y] or [x, y, theta] (metres, radians; theta 0)");
  return std::nullopt;
}

std::optional<std::string> literalText(const YAML::Node& n, ValueType* guess) {
  if (n.IsScalar()) {
    const std::string& s = n.Scalar();
    if (guess) {
      if (s == "true" || s == "false")
        *guess = ValueType::Bool;
      else if (parseLiteral(ValueType::Double, s))
        *guess = ValueType::Double;
      else
        *guess = ValueType::String;
    }
    return s;
  }
  if (n.IsSequence() && (n.size() == 2 || n.size() == 3)) {
    std::string out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      if (!n[i].IsScalar()) return std::nullopt;
      out += (i ? ";" : "") + n[i].Scalar();
    }
    if (guess) *guess = n.size() == 2 ? ValueType::Vec2 : ValueType::Pose2;
    return out;
  }
  return std::nullopt;
}

}  // namespace libero::testing
