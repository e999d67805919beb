// The `plugins:` list of a configuration file.
#include <libero/plugin_loader.hpp>

#include <yaml-cpp/yaml.h>

namespace libero {

bool readPluginEntries(const std::string& configFile, std::vector<std::string>& entries,
                       Diagnostics& diag) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(configFile);
  } catch (const YAML::BadFile&) {
    diag.error({configFile, 0, 0}, "cannot read the configuration file");
    return false;
  } catch (const YAML::Exception& e) {
    diag.error({configFile, e.mark.line + 1, e.mark.column + 1}, "invalid YAML: " + e.msg);
    return false;
  }
  if (!root.IsMap()) return true;  // an empty file, or one without settings: no plugins
  YAML::Node list = root["plugins"];
  if (!list) return true;
  auto at = [&](const YAML::Node& n) {
    return SourceLocation{configFile, n.Mark().line + 1, n.Mark().column + 1};
  };
  if (!list.IsSequence()) {
    diag.error(at(list), "'plugins' must be a list of plugin folders or library files",
               "write plugins: [build/plugins, /opt/team/libero_ball.so]");
    return false;
  }
  bool ok = true;
  for (const auto& item : list) {
    if (!item.IsScalar() || item.Scalar().empty()) {
      diag.error(at(item), "each entry of 'plugins' must be a folder or a library file path");
      ok = false;
      continue;
    }
    entries.push_back(item.Scalar());
  }
  return ok;
}

}  // namespace libero
