#include "aft_stats.hpp"

#include "tetfront/kernel/stats.hpp"

namespace tetfront::aft {

void report(const Stats& st, std::size_t tets, std::size_t max_front, std::size_t leftover_faces,
            bool profile, std::map<std::string, double>& out) {
  out["tets"] = double(tets);
  out["repairs"] = double(st.repairs);
  out["tets_removed"] = double(st.tets_removed);
  out["over_budget"] = st.over_budget ? 1 : 0;
  out["repair_cascade"] = st.repair_cascade ? 1 : 0;
  out["early_test_rate"] = st.early_test_rate ? 1 : 0;
  out["repair_removals"] = st.repair_removals ? 1 : 0;
  out["strict_cycles_skipped"] = static_cast<double>(st.strict_skipped);
  out["stars"] = double(st.stars);
  out["leftover_before_repairs"] = double(st.left_by_advance);
  out["max_front"] = double(max_front);
  out["new_points"] = double(st.new_points);
  out["rounds"] = double(st.rounds + 1);
  out["steps"] = double(st.steps);
  out["candidates"] = double(st.candidates);
  out["visited"] = double(st.visited);
  out["rejected_orientation"] = double(st.rejected_orientation);
  out["rejected_quality"] = double(st.rejected_quality);
  out["rejected_intersection"] = double(st.rejected_intersection);
  out["rejected_inverted_face"] = double(st.rejected_inverted_face);
  out["rejected_front_dihedral"] = double(st.rejected_front_dihedral);
  out["near_faces"] = double(st.near_faces);
  out["conflict_tests"] = double(st.conflict_tests);
  out["leftover_faces"] = double(leftover_faces);
  out["time_s"] = st.t_total;
  if (profile) {
    out["time_octree_s"] = st.t_octree;
    out["time_intersection_s"] = st.t_intersection;
    out["time_update_s"] = st.t_update;
  }
  const PredicateStats& ps = predicate_stats();
  for (auto k : {PredicateKind::Orient2d, PredicateKind::Orient3d})
    for (int l = 0; l < static_cast<int>(Layer::Count); ++l)
      out["predicate_" + std::string(name(k)) + "_" + std::string(name(static_cast<Layer>(l)))] =
          double(ps.at(k, static_cast<Layer>(l)));
}

}  // namespace tetfront::aft
