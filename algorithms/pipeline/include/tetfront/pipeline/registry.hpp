// The registry of named strategies. A strategy turns its parameters into a ready-to-run stage;
// reading the parameters happens there, before any work, so a config file is checked whole
// before the first run. Only this folder knows names; the algorithms take option structs.
#pragma once

#include <functional>
#include <map>
#include <string>

#include "tetfront/mesh/triangle_soup.hpp"
#include "tetfront/pipeline/params.hpp"
#include "tetfront/volume/result.hpp"

namespace tetfront {

using SourceStage = std::function<TriangleSoup()>;
using VolumeStage = std::function<VolumeResult(const TriangleSoup&)>;

template <class Stage>
struct Strategy {
  std::string summary;
  std::function<Stage(const Params&)> make;  ///< reads the parameters; rejects unknown keys
};

const std::map<std::string, Strategy<SourceStage>>& source_strategies();
const std::map<std::string, Strategy<VolumeStage>>& volume_strategies();

/// The named strategy made from params; ConfigError naming `where` for an unknown name.
SourceStage make_source(const std::string& name, const Params& params, const std::string& where);
VolumeStage make_volume_mesher(const std::string& name, const Params& params,
                               const std::string& where);

}  // namespace tetfront
