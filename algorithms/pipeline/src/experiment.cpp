// Config file -> experiment: parse with toml++, expand sweeps, build every stage up front.

#include "tetfront/pipeline/experiment.hpp"

#include <toml++/toml.h>

#include <fstream>
#include <iomanip>
#include <functional>
#include <sstream>

namespace tetfront {
namespace {

std::string at(const std::filesystem::path& file, const toml::source_region& r) {
  return file.string() + ":" + std::to_string(r.begin.line);
}

ParamValue scalar(const toml::node& n, const std::string& where, const std::string& key) {
  if (const auto* v = n.as_integer()) return ParamValue{v->get()};
  if (const auto* v = n.as_floating_point()) return ParamValue{v->get()};
  if (const auto* v = n.as_boolean()) return ParamValue{v->get()};
  if (const auto* v = n.as_string()) return ParamValue{v->get()};
  throw ConfigError(where + ": '" + key + "' must be a number, a boolean, a string or an array of them");
}

struct StageTable {
  std::string strategy, where, label;
  std::vector<std::pair<std::string, std::vector<std::pair<ParamValue, std::string>>>> keys;
};

/// One stage's table. `name` is how errors call it ("[mesher]", "[[mesher]]"); with
/// `labelled`, a string 'label' is read too (default: the strategy).
StageTable read_stage_table(const std::filesystem::path& file, const toml::table& t,
                            const std::string& name, const std::string& default_strategy,
                            bool labelled) {
  StageTable st;
  st.strategy = default_strategy;
  st.where = at(file, t.source());
  for (const auto& [k, v] : t) {
    const std::string key(k.str());
    const std::string where = at(file, v.source());
    if (key == "strategy") {
      if (!v.is_string()) throw ConfigError(where + ": 'strategy' must be a string");
      st.strategy = v.as_string()->get();
      continue;
    }
    if (labelled && key == "label") {
      if (!v.is_string() || v.as_string()->get().empty())
        throw ConfigError(where + ": 'label' must be a non-empty string");
      st.label = v.as_string()->get();
      continue;
    }
    std::vector<std::pair<ParamValue, std::string>> values;
    if (const auto* arr = v.as_array()) {
      if (arr->empty()) throw ConfigError(where + ": '" + key + "' is an empty sweep");
      for (const auto& e : *arr) values.emplace_back(scalar(e, at(file, e.source()), key), at(file, e.source()));
    } else {
      values.emplace_back(scalar(v, where, key), where);
    }
    st.keys.emplace_back(key, std::move(values));
  }
  if (st.strategy.empty()) throw ConfigError(st.where + ": " + name + " needs a 'strategy'");
  if (st.label.empty()) st.label = st.strategy;
  return st;
}

StageTable read_stage(const std::filesystem::path& file, const toml::table& root, const char* name,
                      const std::string& default_strategy = "") {
  const toml::node* node = root.get(name);
  if (!node)
    throw ConfigError(file.string() + ": missing table [" + name + "] (with a 'strategy' key)");
  const toml::table* t = node->as_table();
  if (!t) throw ConfigError(at(file, node->source()) + ": '" + name + "' must be a table");
  return read_stage_table(file, *t, "[" + std::string(name) + "]", default_strategy, false);
}

/// The mesher stages: one [mesher] table, or an array of [[mesher]] tables, each with a distinct
/// label, whose parameters cannot be swept (the rows of different meshers would not share the
/// swept columns).
std::vector<StageTable> read_meshers(const std::filesystem::path& file, const toml::table& root) {
  const toml::node* node = root.get("mesher");
  if (!node || !node->is_array()) return {read_stage(file, root, "mesher")};
  const toml::array& a = *node->as_array();
  if (a.empty()) throw ConfigError(at(file, node->source()) + ": [[mesher]] needs at least one table");
  std::vector<StageTable> out;
  for (const auto& e : a) {
    const toml::table* t = e.as_table();
    if (!t)
      throw ConfigError(at(file, e.source()) + ": 'mesher' must be a table or an array of tables ([[mesher]])");
    StageTable st = read_stage_table(file, *t, "[[mesher]]", "", true);
    for (const auto& [key, values] : st.keys)
      if (values.size() > 1)
        throw ConfigError(values[1].second + ": '" + key +
                          "' cannot be a sweep in [[mesher]] (sweep the source; or give each value its own [[mesher]] with a label)");
    for (const StageTable& other : out)
      if (other.label == st.label)
        throw ConfigError(st.where + ": two [[mesher]] tables are labelled '" + st.label +
                          "' (give each a distinct 'label')");
    out.push_back(std::move(st));
  }
  return out;
}


toml::table parse_file(const std::filesystem::path& file, std::string& text) {
  std::ifstream in(file);
  if (!in) throw ConfigError(file.string() + ": cannot open the config file");
  std::stringstream buf;
  buf << in.rdbuf();
  text = buf.str();
  try {
    return toml::parse(text, file.string());
  } catch (const toml::parse_error& err) {
    throw ConfigError(file.string() + ":" + std::to_string(err.source().begin.line) + ":" +
                      std::to_string(err.source().begin.column) + ": " +
                      std::string(err.description()));
  }
}

Params single_params(const StageTable& st, const std::string& base_dir) {
  Params p(st.where);
  p.set_base_dir(base_dir);
  for (const auto& [key, values] : st.keys) {
    if (values.size() != 1) throw ConfigError(values[1].second + ": '" + key + "' cannot be a sweep here");
    p.set(key, values[0].first, values[0].second);
  }
  return p;
}

}  // namespace

VolumeStage load_mesher(const std::filesystem::path& file, const std::string& strategy,
                        const std::vector<std::pair<std::string, ParamValue>>& overrides) {
  auto with_overrides = [&](Params p) {
    for (const auto& [k, v] : overrides) p.set(k, v, "command line option for '" + k + "'");
    return p;
  };
  if (file.empty())
    return make_volume_mesher(strategy, with_overrides(Params("command line")), "command line");
  std::string text;
  const toml::table root = parse_file(file, text);
  for (const auto& [k, v] : root)
    if (k.str() != "mesher")
      throw ConfigError(at(file, v.source()) + ": unknown key '" + std::string(k.str()) +
                        "' (a mesher config holds a [mesher] table)");
  if (!root.get("mesher"))
    return make_volume_mesher(strategy, with_overrides(Params(file.string())), file.string());
  StageTable st = read_stage(file, root, "mesher", strategy);
  return make_volume_mesher(st.strategy, with_overrides(single_params(st, file.parent_path().string())),
                            st.where);
}


namespace {
/// An array of strings; `where` and `key` name it in the error.
std::vector<std::string> string_array(const toml::node& v, const std::string& where,
                                      const std::string& key) {
  const std::string msg = where + ": '" + key + "' must be an array of strings";
  const auto* a = v.as_array();
  if (!a) throw ConfigError(msg);
  std::vector<std::string> out;
  for (const auto& x : *a) {
    if (!x.is_string()) throw ConfigError(msg);
    out.push_back(x.as_string()->get());
  }
  return out;
}

/// A [reference] table: title, note, columns (strings), rows (arrays of numbers or strings, one
/// entry per column).
Experiment::Reference read_reference(const std::filesystem::path& file, const toml::node& v) {
  const std::string where = at(file, v.source());
  const auto* t = v.as_table();
  if (!t) throw ConfigError(where + ": [reference] must be a table");
  Experiment::Reference r;
  for (const auto& [k, x] : *t) {
    const std::string key(k.str());
    const std::string here = at(file, x.source());
    if (key == "title" || key == "note") {
      if (!x.is_string()) throw ConfigError(here + ": '" + key + "' must be a string");
      (key == "title" ? r.title : r.note) = x.as_string()->get();
    } else if (key == "columns") {
      r.columns = string_array(x, here, key);
    } else if (key == "rows") {
      const auto* a = x.as_array();
      if (!a) throw ConfigError(here + ": 'rows' must be an array of arrays");
      for (const auto& row : *a) {
        const auto* ra = row.as_array();
        if (!ra) throw ConfigError(at(file, row.source()) + ": each row must be an array");
        std::vector<std::string> cells;
        for (const auto& c : *ra) {
          if (const auto* i = c.as_integer()) cells.push_back(std::to_string(i->get()));
          else if (const auto* d = c.as_floating_point()) {
            std::ostringstream os;
            os << std::setprecision(6) << d->get();
            cells.push_back(os.str());
          } else if (const auto* str = c.as_string()) cells.push_back(str->get());
          else throw ConfigError(at(file, c.source()) + ": a cell must be a number or a string");
        }
        r.rows.push_back(std::move(cells));
      }
    } else {
      throw ConfigError(here + ": unknown key '" + key + "' in [reference] (expected title, note, columns, rows)");
    }
  }
  if (r.columns.empty()) throw ConfigError(where + ": [reference] needs 'columns'");
  for (std::size_t i = 0; i < r.rows.size(); ++i)
    if (r.rows[i].size() != r.columns.size())
      throw ConfigError(where + ": [reference] row " + std::to_string(i + 1) + " has " +
                        std::to_string(r.rows[i].size()) + " cells for " +
                        std::to_string(r.columns.size()) + " columns");
  return r;
}
}  // namespace

std::string RunPoint::label() const {
  if (sweep.empty()) return "base";
  std::string s;
  for (const auto& [k, v] : sweep) s += (s.empty() ? "" : " ") + k.substr(k.find('.') + 1) + "=" + v;
  return s;
}

Experiment load_experiment(const std::filesystem::path& file) {
  Experiment e;
  e.file = file;
  const toml::table root = parse_file(file, e.config_text);
  e.name = file.stem().string();
  for (const auto& [k, v] : root) {
    const std::string key(k.str());
    const std::string where = at(file, v.source());
    if (key == "name") {
      if (!v.is_string()) throw ConfigError(where + ": 'name' must be a string");
      e.name = v.as_string()->get();
    } else if (key == "description") {
      if (!v.is_string()) throw ConfigError(where + ": 'description' must be a string");
      e.description = v.as_string()->get();
    } else if (key == "repeats") {
      const auto* n = v.as_integer();
      if (!n || n->get() < 1 || n->get() > 1000)
        throw ConfigError(where + ": 'repeats' must be an integer in 1..1000");
      e.repeats = static_cast<int>(n->get());
    } else if (key == "stat_columns") {
      e.stat_columns = string_array(v, where, key);
    } else if (key == "reference") {
      e.reference = read_reference(file, v);
    } else if (key != "source" && key != "mesher") {
      throw ConfigError(where + ": unknown key '" + key +
                        "' (expected name, description, repeats, stat_columns, [source], [mesher] "
                        "or [[mesher]], [reference])");
    }
  }
  const StageTable source = read_stage(file, root, "source");
  const std::vector<StageTable> meshers = read_meshers(file, root);
  const bool several = meshers.size() > 1;
  const std::string base_dir = file.parent_path().string();

  // The cartesian product of all swept keys, in order of appearance (the first varies fastest;
  // the source's, then the single mesher's). With several meshers, every point of the product
  // runs each of them in turn, and the label is a column of its own, "mesher".
  struct Dim {
    const StageTable* stage;
    std::size_t key;
  };
  std::vector<Dim> dims;
  auto add_dims = [&](const StageTable& st, const char* prefix) {
    for (std::size_t k = 0; k < st.keys.size(); ++k)
      if (st.keys[k].second.size() > 1) {
        dims.push_back({&st, k});
        e.sweep_keys.push_back(prefix + st.keys[k].first);
      }
  };
  add_dims(source, "source.");
  if (!several) add_dims(meshers.front(), "mesher.");
  if (several) e.sweep_keys.push_back("mesher");

  std::vector<std::size_t> choice(dims.size(), 0);
  for (;;) {
    for (const StageTable& mesher : meshers) {
      RunPoint p;
      auto params_of = [&](const StageTable& st, const char* prefix) {
        Params params(st.where);
        params.set_base_dir(base_dir);
        for (std::size_t k = 0; k < st.keys.size(); ++k) {
          const auto& [key, values] = st.keys[k];
          std::size_t pick = 0;
          for (std::size_t d = 0; d < dims.size(); ++d)
            if (dims[d].stage == &st && dims[d].key == k) pick = choice[d];
          params.set(key, values[pick].first, values[pick].second);
          if (values.size() > 1) {
            // A swept file is shown by its name: the folders are the same for all of them.
            std::string shown = to_string(values[pick].first);
            if (key == "path") shown = std::filesystem::path(shown).filename().string();
            p.sweep.emplace_back(prefix + key, shown);
          }
        }
        return params;
      };
      const Params source_params = params_of(source, "source.");
      const Params mesher_params = params_of(mesher, "mesher.");
      if (several) p.sweep.emplace_back("mesher", mesher.label);
      p.source_name = source.strategy;
      p.mesher_name = mesher.strategy;
      p.mesher_label = mesher.label;
      p.source = make_source(source.strategy, source_params, source.where);
      p.mesher = make_volume_mesher(mesher.strategy, mesher_params, mesher.where);
      e.points.push_back(std::move(p));
    }
    std::size_t d = 0;
    for (; d < dims.size(); ++d) {
      if (++choice[d] < dims[d].stage->keys[dims[d].key].second.size()) break;
      choice[d] = 0;
    }
    if (d == dims.size()) break;
  }
  return e;
}

}  // namespace tetfront
