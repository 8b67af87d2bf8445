#include "tetfront/pipeline/params.hpp"

#include <cmath>
#include <sstream>

namespace tetfront {

std::string to_string(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, std::string>) return x;
        else if constexpr (std::is_same_v<T, bool>) return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, double>) {
          std::ostringstream os;
          os << x;
          return os.str();
        } else return std::to_string(x);
      },
      v);
}

void Params::set(const std::string& key, ParamValue value, std::string where) {
  items_[key] = Item{std::move(value), std::move(where)};
}

const Params::Item* Params::find(const std::string& key) const {
  const auto it = items_.find(key);
  if (it == items_.end()) return nullptr;
  it->second.used = true;
  return &it->second;
}

const std::string& Params::where(const std::string& key) const {
  const auto it = items_.find(key);
  return it == items_.end() ? where_ : it->second.where;
}

double Params::get_double(const std::string& key, double fallback) const {
  const Item* i = find(key);
  if (!i) return fallback;
  if (const auto* d = std::get_if<double>(&i->value)) return *d;
  if (const auto* n = std::get_if<std::int64_t>(&i->value)) return static_cast<double>(*n);
  throw ConfigError(i->where + ": '" + key + "' must be a number");
}

std::int64_t Params::get_int(const std::string& key, std::int64_t fallback) const {
  const Item* i = find(key);
  if (!i) return fallback;
  if (const auto* n = std::get_if<std::int64_t>(&i->value)) return *n;
  throw ConfigError(i->where + ": '" + key + "' must be an integer");
}

bool Params::get_bool(const std::string& key, bool fallback) const {
  const Item* i = find(key);
  if (!i) return fallback;
  if (const auto* b = std::get_if<bool>(&i->value)) return *b;
  throw ConfigError(i->where + ": '" + key + "' must be true or false");
}

std::string Params::get_string(const std::string& key, const std::string& fallback) const {
  const Item* i = find(key);
  if (!i) return fallback;
  if (const auto* s = std::get_if<std::string>(&i->value)) return *s;
  throw ConfigError(i->where + ": '" + key + "' must be a string");
}

std::string Params::require_string(const std::string& key) const {
  if (!has(key)) throw ConfigError(where_ + ": missing key '" + key + "'");
  return get_string(key, "");
}

void Params::reject_unknown(const std::string& strategy) const {
  for (const auto& [key, item] : items_)
    if (!item.used)
      throw ConfigError(item.where + ": unknown key '" + key + "' for strategy '" + strategy + "'");
}

}  // namespace tetfront
