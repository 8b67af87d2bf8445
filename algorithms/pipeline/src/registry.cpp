#include "tetfront/pipeline/registry.hpp"

#include <filesystem>

#include "tetfront/mesh/io.hpp"
#include "tetfront/surface/builtin.hpp"
#include "tetfront/volume/aft.hpp"
#include "tetfront/volume/cgal_mesh3.hpp"
#include "tetfront/volume/delaunay_mesh.hpp"
#include "tetfront/volume/gmsh_mesher.hpp"
#include "tetfront/volume/netgen_mesher.hpp"
#include "tetfront/volume/tetgen_mesher.hpp"

namespace tetfront {
namespace {

int int_in(const Params& p, const std::string& key, std::int64_t fallback, int lo, int hi) {
  const std::int64_t v = p.get_int(key, fallback);
  if (v < lo || v > hi)
    throw ConfigError(p.where(key) + ": '" + key + "' must be in " + std::to_string(lo) + ".." +
                      std::to_string(hi) + ", got " + std::to_string(v));
  return static_cast<int>(v);
}

/// A path from a config: a relative one is taken from the config file's folder.
std::filesystem::path in_base_dir(const Params& p, const std::filesystem::path& path) {
  return path.is_relative() && !p.base_dir().empty() ? p.base_dir() / path : path;
}

double non_negative(const Params& p, const std::string& key, double fallback) {
  const double v = p.get_double(key, fallback);
  if (!(v >= 0)) throw ConfigError(p.where(key) + ": '" + key + "' must be >= 0");
  return v;
}

/// The AFT's options from a [mesher] table (the keys of "aft" and "aft+delaunay").
AftOptions aft_options(const Params& p) {
  AftOptions o;
  const std::string pred = p.get_string("predicates", "exact");
  try {
    o.predicates = policy_from_name(pred);
  } catch (const std::invalid_argument& e) {
    throw ConfigError(p.where("predicates") + ": " + e.what());
  }
  const std::string size = p.get_string("size", "coarsening");
  if (size == "coarsening") {
    o.size.kind = SizeField::Kind::Coarsening;
    o.size.k = p.get_double("coarsening", 1.0);
    if (!(o.size.k >= 1))
      throw ConfigError(p.where("coarsening") + ": 'coarsening' must be >= 1");
  } else if (size == "function") {
    o.size.h0 = p.get_double("h", 0);
    o.size.gradient = p.get_double("gradient", 0);
    o.size.kind = o.size.gradient == 0 ? SizeField::Kind::Constant : SizeField::Kind::Graded;
    o.size.centre = {p.get_double("centre_x", 0), p.get_double("centre_y", 0),
                     p.get_double("centre_z", 0)};
    if (!(o.size.h0 > 0)) throw ConfigError(p.where("h") + ": size = \"function\" needs h > 0");
  } else if (size == "background") {
    const std::string given = p.get_string("background", "");
    const std::filesystem::path file = in_base_dir(p, given);
    if (given.empty()) throw ConfigError(p.where("size") + ": size = \"background\" needs 'background', a tet mesh file");
    try {
      o.size.background = std::make_shared<const BackgroundSize>(read_volume(file));
    } catch (const std::exception& e) {
      throw ConfigError(p.where("background") + ": " + e.what());
    }
    o.size.kind = SizeField::Kind::Background;
  } else {
    throw ConfigError(p.where("size") + ": 'size' must be \"coarsening\", \"function\" or \"background\"");
  }
  const std::string order =
      p.get_string("order", o.order == CandidateOrder::Quality ? "quality" : "distance");
  if (order == "distance") o.order = CandidateOrder::Distance;
  else if (order == "quality") o.order = CandidateOrder::Quality;
  else throw ConfigError(p.where("order") + ": 'order' must be \"distance\" or \"quality\"");
  o.min_quality = non_negative(p, "min_quality", o.min_quality);
  o.first_round_quality = non_negative(p, "first_round_quality", o.first_round_quality);
  o.shape_scale = non_negative(p, "shape_scale", o.shape_scale);
  o.relax = non_negative(p, "relax", o.relax);
  if (!(o.relax > 0 && o.relax < 1))
    throw ConfigError(p.where("relax") + ": 'relax' must be in (0, 1)");
  o.vicinity = non_negative(p, "vicinity", o.vicinity);
  o.search_radius = non_negative(p, "search_radius", o.search_radius);
  o.new_point_weight = non_negative(p, "new_point_weight", o.new_point_weight);
  o.min_front_dihedral_deg = non_negative(p, "min_front_dihedral", o.min_front_dihedral_deg);
  o.max_rounds = int_in(p, "max_rounds", o.max_rounds, 1, 100000);
  o.repairs = int_in(p, "repairs", o.repairs, 0, 100000);
  o.closing = p.get_bool("closing", o.closing);
  o.heap_area_class = non_negative(p, "heap_area_class", o.heap_area_class);
  o.fallback_keep = non_negative(p, "fallback_keep", o.fallback_keep);
  o.strict_repairs = int_in(p, "strict_repairs", o.strict_repairs, 0, 100000);
  o.skip_stalled_strict = p.get_bool("skip_stalled_strict", o.skip_stalled_strict);
  o.size_smoothing = non_negative(p, "size_smoothing", o.size_smoothing);
  o.max_repair_layers = int_in(p, "max_repair_layers", o.max_repair_layers, 0, 100);
  o.star_faces = int_in(p, "star_faces", o.star_faces, 0, 1000000);
  o.max_tets_per_face = non_negative(p, "max_tets_per_face", o.max_tets_per_face);
  o.max_tests_per_step = non_negative(p, "max_tests_per_step", o.max_tests_per_step);
  o.rate_after_tests = non_negative(p, "rate_after_tests", o.rate_after_tests);
  o.early_max_tests_per_step = non_negative(p, "early_max_tests_per_step", o.early_max_tests_per_step);
  o.early_rate_after_tests = non_negative(p, "early_rate_after_tests", o.early_rate_after_tests);
  o.max_front_per_face = non_negative(p, "max_front_per_face", o.max_front_per_face);
  o.max_repair_growth = non_negative(p, "max_repair_growth", o.max_repair_growth);
  o.repair_growth_slack = non_negative(p, "repair_growth_slack", o.repair_growth_slack);
  o.max_removed_per_face = non_negative(p, "max_removed_per_face", o.max_removed_per_face);
  o.removed_slack = non_negative(p, "removed_slack", o.removed_slack);
  o.profile = p.get_bool("profile", false);
  return o;
}

DelaunayMeshOptions delaunay_options(const Params& p) {
  DelaunayMeshOptions o;
  o.max_steiner = static_cast<std::size_t>(int_in(p, "max_steiner", 0, 0, 1 << 30));
  o.max_rounds = int_in(p, "max_rounds_recovery", o.max_rounds, 1, 1000000);
  o.onto_edges_after = static_cast<std::uint32_t>(int_in(p, "onto_edges_after", o.onto_edges_after, 0, 1 << 30));
  o.max_hole_points = static_cast<std::uint32_t>(int_in(p, "max_hole_points", o.max_hole_points, 0, 1 << 30));
  o.max_hole_points_in_patches = static_cast<std::uint32_t>(
      int_in(p, "max_hole_points_in_patches", o.max_hole_points_in_patches, 0, 1 << 30));
  o.max_layers = int_in(p, "max_layers", o.max_layers, 0, 1000);
  o.min_layers = int_in(p, "min_layers", o.min_layers, 0, 1000);
  o.quality_layers = int_in(p, "quality_layers", o.quality_layers, 0, 1000);
  o.accept_quality = non_negative(p, "accept_quality", o.accept_quality);
  o.refine_quality = non_negative(p, "refine_quality", o.refine_quality);
  o.max_refine_points = static_cast<std::size_t>(int_in(p, "max_refine_points", 0, 0, 1 << 30));
  o.placement_floor = non_negative(p, "placement_floor", o.placement_floor);
  o.improve_quality = non_negative(p, "improve_quality", o.improve_quality);
  o.improve_passes = int_in(p, "improve_passes", o.improve_passes, 0, 1000);
  o.improve_focus_quality = non_negative(p, "improve_focus_quality", o.improve_focus_quality);
  o.improve_focus_passes = int_in(p, "improve_focus_passes", o.improve_focus_passes, 0, 1000);
  o.improve_collapse_first = non_negative(p, "improve_collapse_first", o.improve_collapse_first);
  o.split_surface = p.get_bool("split_surface", o.split_surface);
  o.whole_first_over_budget = p.get_bool("whole_first_over_budget", o.whole_first_over_budget);
  o.whole_in_parallel = p.get_bool("whole_in_parallel", o.whole_in_parallel);
  return o;
}

double in_unit_interval(const Params& p, const std::string& key, double fallback) {
  const double v = p.get_double(key, fallback);
  if (!(v >= 0 && v <= 1)) throw ConfigError(p.where(key) + ": '" + key + "' must be in [0, 1]");
  return v;
}

/// Gmsh's 3D Delaunay or HXT: `optimize` (Mesh.Optimize, default on), `verbose`.
Strategy<VolumeStage> gmsh_strategy(GmshOptions::Algorithm algorithm, const char* name,
                                    const char* summary) {
  return {summary, [algorithm, name](const Params& p) -> VolumeStage {
            GmshOptions o;
            o.algorithm = algorithm;
            o.optimize = p.get_bool("optimize", o.optimize);
            o.verbose = p.get_bool("verbose", o.verbose);
            p.reject_unknown(name);
            return [o](const TriangleSoup& s) { return mesh_gmsh(s, o); };
          }};
}

}  // namespace

const std::map<std::string, Strategy<SourceStage>>& source_strategies() {
  static const std::map<std::string, Strategy<SourceStage>> kSources{
      {"box",
       {"unit cube, n x n squares per face split in two (n)",
        [](const Params& p) -> SourceStage {
          const int n = int_in(p, "n", 4, 1, 2000);
          p.reject_unknown("box");
          return [n] { return make_box(n); };
        }}},
      {"sphere",
       {"unit sphere from an icosahedron subdivided `level` times",
        [](const Params& p) -> SourceStage {
          const int level = int_in(p, "level", 2, 0, 10);
          p.reject_unknown("sphere");
          return [level] { return make_icosphere(level); };
        }}},
      {"file",
       {"a surface file: OFF, STL, OBJ, PLY, Medit, Gmsh, Ani3D (path)",
        [](const Params& p) -> SourceStage {
          const std::filesystem::path path = in_base_dir(p, p.require_string("path"));
          p.reject_unknown("file");
          return [path] { return read_surface(path); };
        }}},
  };
  return kSources;
}

const std::map<std::string, Strategy<VolumeStage>>& volume_strategies() {
  static const std::map<std::string, Strategy<VolumeStage>> kMeshers{
      {"aft",
       {"the advancing front technique (Algorithm 3); may leave a front",
        [](const Params& p) -> VolumeStage {
          const AftOptions o = aft_options(p);
          p.reject_unknown("aft");
          return [o](const TriangleSoup& s) { return mesh_aft(s, o); };
        }}},
      {"aft+delaunay",
       {"the paper's pipeline: AFT, then the Delaunay method on what it left (keeps the surface)",
        [](const Params& p) -> VolumeStage {
          const AftOptions a = aft_options(p);
          const DelaunayMeshOptions d = delaunay_options(p);
          p.reject_unknown("aft+delaunay");
          return [a, d](const TriangleSoup& s) { return mesh_aft_delaunay(s, a, d); };
        }}},
      {"delaunay",
       {"the Delaunay method alone (Section 3: geometry and boundary conformity recovery)",
        [](const Params& p) -> VolumeStage {
          const DelaunayMeshOptions d = delaunay_options(p);
          p.reject_unknown("delaunay");
          return [d](const TriangleSoup& s) { return mesh_delaunay(s, d); };
        }}},
      {"cgal-mesh3",
       {"CGAL Mesh_3 on the polyhedral domain (remeshes the surface)",
        [](const Params& p) -> VolumeStage {
          CgalMesh3Options o;
          o.facet_angle = non_negative(p, "facet_angle", o.facet_angle);
          o.facet_size = non_negative(p, "facet_size", o.facet_size);
          o.facet_distance = non_negative(p, "facet_distance", o.facet_distance);
          o.cell_radius_edge_ratio =
              non_negative(p, "cell_radius_edge_ratio", o.cell_radius_edge_ratio);
          o.cell_size = non_negative(p, "cell_size", o.cell_size);
          o.features = p.get_bool("features", o.features);
          p.reject_unknown("cgal-mesh3");
          return [o](const TriangleSoup& s) { return mesh_cgal_mesh3(s, o); };
        }}},
      {"gmsh-delaunay", gmsh_strategy(GmshOptions::Algorithm::Delaunay, "gmsh-delaunay",
                                      "Gmsh's 3D Delaunay, one thread (keeps the surface)")},
      {"gmsh-hxt", gmsh_strategy(GmshOptions::Algorithm::Hxt, "gmsh-hxt",
                                 "Gmsh's HXT, one thread (keeps the surface)")},
      {"netgen",
       {"Netgen through nglib (keeps the surface)",
        [](const Params& p) -> VolumeStage {
          NetgenOptions o;
          o.maxh = non_negative(p, "maxh", o.maxh);
          o.fineness = in_unit_interval(p, "fineness", o.fineness);
          o.grading = in_unit_interval(p, "grading", o.grading);
          o.optsteps = int_in(p, "optsteps", o.optsteps, 0, 100);
          o.verbose = p.get_bool("verbose", o.verbose);
          p.reject_unknown("netgen");
          return [o](const TriangleSoup& s) { return mesh_netgen(s, o); };
        }}},
      {"tetgen",
       {"the TetGen program, switches -pYq1.4Q (keeps the surface with Y)",
        [](const Params& p) -> VolumeStage {
          TetgenOptions o;
          o.switches = p.get_string("switches", o.switches);
          // A bare name is looked up on PATH; a path is taken from the config's folder.
          o.binary = p.get_string("binary", o.binary);
          if (o.binary.find('/') != std::string::npos) o.binary = in_base_dir(p, o.binary).string();
          p.reject_unknown("tetgen");
          try {
            check_tetgen_switches(o.switches);
          } catch (const std::invalid_argument& e) {
            throw ConfigError(p.where("switches") + ": " + e.what());
          }
          try {
            tetgen_program(o.binary);
          } catch (const std::runtime_error& e) {
            throw ConfigError(p.where("binary") + ": " + e.what());
          }
          return [o](const TriangleSoup& s) { return mesh_tetgen(s, o); };
        }}},
  };
  return kMeshers;
}

namespace {
template <class Stage>
Stage make(const std::map<std::string, Strategy<Stage>>& all, const char* what,
           const std::string& name, const Params& params, const std::string& where) {
  const auto it = all.find(name);
  if (it == all.end()) {
    std::string known;
    for (const auto& [n, s] : all) known += (known.empty() ? "" : ", ") + n;
    throw ConfigError(where + ": unknown " + what + " strategy '" + name + "' (known: " + known + ")");
  }
  return it->second.make(params);
}
}  // namespace

SourceStage make_source(const std::string& name, const Params& params, const std::string& where) {
  return make(source_strategies(), "source", name, params, where);
}

VolumeStage make_volume_mesher(const std::string& name, const Params& params,
                               const std::string& where) {
  return make(volume_strategies(), "volume mesher", name, params, where);
}

}  // namespace tetfront
