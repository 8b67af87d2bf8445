// Stage parameters as read from a config file: typed values that remember where they were
// written, so that every error names the file and line. Strategies read what they know; any key
// left unread is an unknown key, and an error.
#pragma once

#include <cstdint>
#include <map>
#include <stdexcept>
#include <string>
#include <variant>

namespace tetfront {

struct ConfigError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using ParamValue = std::variant<std::int64_t, double, bool, std::string>;

std::string to_string(const ParamValue& v);

class Params {
 public:
  Params() = default;
  /// `where` is "file:line" of the table, for errors about missing keys.
  explicit Params(std::string where) : where_(std::move(where)) {}

  void set(const std::string& key, ParamValue value, std::string where);
  bool has(const std::string& key) const { return items_.count(key) > 0; }

  double get_double(const std::string& key, double fallback) const;
  std::int64_t get_int(const std::string& key, std::int64_t fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;
  std::string get_string(const std::string& key, const std::string& fallback) const;
  std::string require_string(const std::string& key) const;

  /// Throws ConfigError naming the first key nobody read ("file:line: unknown key 'x' for
  /// strategy 'box'"). Call after a strategy has read its parameters.
  void reject_unknown(const std::string& strategy) const;
  const std::string& where() const { return where_; }
  /// The folder that relative paths are taken from (the config file's).
  const std::string& base_dir() const { return base_dir_; }
  void set_base_dir(std::string d) { base_dir_ = std::move(d); }
  const std::string& where(const std::string& key) const;

 private:
  struct Item {
    ParamValue value;
    std::string where;
    mutable bool used = false;
  };
  const Item* find(const std::string& key) const;
  std::map<std::string, Item> items_;
  std::string where_;
  std::string base_dir_;
};

}  // namespace tetfront
