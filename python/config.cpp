// Configurations given from Python (bindings.h: make_config).
#include <string>

#include "htkio/base/strings.h"
#include "python/bindings.h"

namespace ghtk::py {

namespace {

// A Python value as a config file would spell it (True -> T).
std::string config_value(const pb::handle& value) {
  if (pb::isinstance<pb::bool_>(value)) return value.cast<bool>() ? "T" : "F";
  return pb::str(value).cast<std::string>();
}

}  // namespace

Config make_config(const pb::object& config) {
  Config cfg;
  if (config.is_none()) return cfg;
  if (pb::isinstance<pb::str>(config)) {
    cfg.load_file(config.cast<std::string>());
    return cfg;
  }
  for (const auto& [key, value] : config.cast<pb::dict>()) {
    const std::string k = key.cast<std::string>();
    const size_t colon = k.find(':');
    const std::string module = colon == std::string::npos ? "" : std::string(trim(k.substr(0, colon)));
    const std::string name = colon == std::string::npos ? k : k.substr(colon + 1);
    cfg.set(module, std::string(trim(name)), config_value(value));
  }
  return cfg;
}

}  // namespace ghtk::py
