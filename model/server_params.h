#pragma once
// The numeric values of `(server_param ...)` / `(player_param ...)` by name, as the
// server sent them. Strings (log dirs, ...) are kept aside by the decoder that read them.
#include <map>
#include <string>

namespace model {

struct ParamSet {
  std::map<std::string, double, std::less<>> values;

  double get(std::string_view name, double fallback) const {
    const auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
  }
  bool has(std::string_view name) const { return values.find(name) != values.end(); }
  bool operator==(const ParamSet&) const = default;
};

}  // namespace model
