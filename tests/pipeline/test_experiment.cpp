// Config files: sweeps expand, and every mistake is an error naming the file and line.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tetfront/pipeline/experiment.hpp"

namespace tetfront {
namespace {

namespace fs = std::filesystem;

fs::path write_config(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "tetfront-test-configs";
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p;
}

std::string error_of(const fs::path& p) {
  try {
    load_experiment(p);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

const char* kGood = R"(name = "t"
repeats = 2
[source]
strategy = "box"
n = [1, 2, 3]
[mesher]
strategy = "cgal-mesh3"
cell_size = [0.5, 0.25]
)";

TEST(Experiment, SweepsExpandToTheCartesianProduct) {
  const Experiment e = load_experiment(write_config("good.toml", kGood));
  EXPECT_EQ(e.name, "t");
  EXPECT_EQ(e.repeats, 2);
  ASSERT_EQ(e.points.size(), 6u);
  EXPECT_EQ(e.sweep_keys, (std::vector<std::string>{"source.n", "mesher.cell_size"}));
  EXPECT_EQ(e.points[0].label(), "n=1 cell_size=0.5");
  EXPECT_EQ(e.points[5].label(), "n=3 cell_size=0.25");
  EXPECT_EQ(e.points[0].source().triangles.size(), 12u);
  EXPECT_EQ(e.points[1].source().triangles.size(), 48u);
}

TEST(Experiment, ErrorsNameTheFileAndLine) {
  struct Case {
    const char* file;
    const char* text;
    const char* expect;
  };
  const Case cases[] = {
      {"unknown_key.toml", "[source]\nstrategy = \"box\"\nsize = 3\n[mesher]\nstrategy = \"cgal-mesh3\"\n",
       "unknown_key.toml:3: unknown key 'size' for strategy 'box'"},
      {"unknown_strategy.toml", "[source]\nstrategy = \"torus\"\n[mesher]\nstrategy = \"cgal-mesh3\"\n",
       "unknown_strategy.toml:1: unknown source strategy 'torus'"},
      {"unknown_top.toml", "repeat = 3\n[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"cgal-mesh3\"\n",
       "unknown_top.toml:1: unknown key 'repeat'"},
      {"bad_type.toml", "[source]\nstrategy = \"box\"\nn = \"four\"\n[mesher]\nstrategy = \"cgal-mesh3\"\n",
       "bad_type.toml:3: 'n' must be an integer"},
      {"out_of_range.toml", "[source]\nstrategy = \"box\"\nn = 0\n[mesher]\nstrategy = \"cgal-mesh3\"\n",
       "out_of_range.toml:3: 'n' must be in 1..2000"},
      {"syntax.toml", "[source]\nstrategy = \"box\nn = 2\n", "syntax.toml:2:"},
      {"no_mesher.toml", "[source]\nstrategy = \"box\"\n", "missing table [mesher]"},
      {"mesher_key.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"cgal-mesh3\"\ncell = 1\n",
       "mesher_key.toml:5: unknown key 'cell' for strategy 'cgal-mesh3'"},
      {"no_background.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"aft\"\nsize = \"background\"\n",
       "no_background.toml:5: size = \"background\" needs 'background'"},
      {"bad_background.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"aft\"\nsize = \"background\"\nbackground = \"nothere.mesh\"\n",
       "bad_background.toml:6: "},
      {"bad_reference.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"aft\"\n[reference]\ncolumns = [\"N_F\", \"N_T\"]\nrows = [[1, 2], [3]]\n",
       "bad_reference.toml:5: [reference] row 2 has 1 cells for 2 columns"},
      {"bad_stat_columns.toml", "stat_columns = 3\n[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"aft\"\n",
       "bad_stat_columns.toml:1: 'stat_columns' must be an array of strings"},
      {"empty_sweep.toml", "[source]\nstrategy = \"box\"\nn = []\n[mesher]\nstrategy = \"cgal-mesh3\"\n",
       "empty_sweep.toml:3: 'n' is an empty sweep"},
      // The comparison meshers check their keys and values like the others.
      {"gmsh_key.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"gmsh-hxt\"\nthreads = 2\n",
       "gmsh_key.toml:5: unknown key 'threads' for strategy 'gmsh-hxt'"},
      {"gmsh_type.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"gmsh-delaunay\"\noptimize = 1\n",
       "gmsh_type.toml:5: 'optimize' must be"},
      {"netgen_range.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"netgen\"\nfineness = 2.0\n",
       "netgen_range.toml:5: 'fineness' must be in [0, 1]"},
      {"netgen_key.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"netgen\"\nmax_h = 0.1\n",
       "netgen_key.toml:5: unknown key 'max_h' for strategy 'netgen'"},
      {"tetgen_switches.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"tetgen\"\nswitches = \"pYq1.4\"\n",
       "tetgen_switches.toml:5: mesh_tetgen: switches \"pYq1.4\": must start with '-'"},
      {"tetgen_binary.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"tetgen\"\nbinary = \"no-such-tetgen\"\n",
       "tetgen_binary.toml:5: mesh_tetgen: the TetGen program 'no-such-tetgen' was not found on PATH"},
      // [[mesher]]: labels distinct, no sweeps, tables only, each checked like [mesher].
      {"mesher_labels.toml", "[source]\nstrategy = \"box\"\n[[mesher]]\nstrategy = \"aft\"\n[[mesher]]\nstrategy = \"aft\"\ncoarsening = 1.2\n",
       "mesher_labels.toml:5: two [[mesher]] tables are labelled 'aft'"},
      {"mesher_sweep.toml", "[source]\nstrategy = \"box\"\n[[mesher]]\nstrategy = \"aft\"\ncoarsening = [1.0, 1.2]\n",
       "mesher_sweep.toml:5: 'coarsening' cannot be a sweep in [[mesher]]"},
      {"mesher_no_strategy.toml", "[source]\nstrategy = \"box\"\n[[mesher]]\nstrategy = \"aft\"\n[[mesher]]\nlabel = \"x\"\n",
       "mesher_no_strategy.toml:5: [[mesher]] needs a 'strategy'"},
      {"mesher_bad_label.toml", "[source]\nstrategy = \"box\"\n[[mesher]]\nstrategy = \"aft\"\nlabel = 3\n",
       "mesher_bad_label.toml:5: 'label' must be a non-empty string"},
      {"mesher_key_in_array.toml", "[source]\nstrategy = \"box\"\n[[mesher]]\nstrategy = \"aft\"\n[[mesher]]\nstrategy = \"netgen\"\nlabel = \"ng\"\ngrading = -1.0\n",
       "mesher_key_in_array.toml:8: 'grading' must be in [0, 1]"},
      {"mesher_not_tables.toml", "mesher = [1, 2]\n[source]\nstrategy = \"box\"\n",
       "mesher_not_tables.toml:1: 'mesher' must be a table or an array of tables"},
      {"label_in_single.toml", "[source]\nstrategy = \"box\"\n[mesher]\nstrategy = \"aft\"\nlabel = \"a\"\n",
       "label_in_single.toml:5: unknown key 'label' for strategy 'aft'"},
  };
  for (const Case& c : cases) {
    const std::string err = error_of(write_config(c.file, c.text));
    EXPECT_NE(err.find(c.expect), std::string::npos) << c.file << ": got \"" << err << "\"";
  }
  EXPECT_NE(error_of("/nonexistent/x.toml").find("cannot open"), std::string::npos);
}

TEST(Experiment, SeveralMeshersRunSideBySide) {
  const Experiment e = load_experiment(write_config("several.toml", R"toml(name = "several"
[source]
strategy = "box"
n = [2, 3]
[[mesher]]
strategy = "aft"
coarsening = 1.2
[[mesher]]
label = "hxt"
strategy = "gmsh-hxt"
[[mesher]]
strategy = "netgen"
[[mesher]]
strategy = "tetgen"
)toml"));
  ASSERT_EQ(e.points.size(), 8u);
  EXPECT_EQ(e.sweep_keys, (std::vector<std::string>{"source.n", "mesher"}));
  // The meshers vary fastest: each source point's rows are side by side.
  EXPECT_EQ(e.points[0].label(), "n=2 mesher=aft");
  EXPECT_EQ(e.points[1].label(), "n=2 mesher=hxt");
  EXPECT_EQ(e.points[1].mesher_name, "gmsh-hxt");
  EXPECT_EQ(e.points[3].label(), "n=2 mesher=tetgen");
  EXPECT_EQ(e.points[4].label(), "n=3 mesher=aft");
  const auto records = run_experiment(e, {});
  ASSERT_EQ(records.size(), 8u);
  for (std::size_t i = 0; i < records.size(); ++i) {
    EXPECT_TRUE(records[i].valid) << e.points[i].label() << ": " << records[i].first_problem;
    EXPECT_TRUE(records[i].surface_kept) << e.points[i].label();
    EXPECT_EQ(records[i].leftover_faces, 0u) << e.points[i].label();
    EXPECT_EQ(records[i].volume_fraction, 1.0) << e.points[i].label();
  }
  const fs::path out = fs::temp_directory_path() / "tetfront-test-results-several";
  fs::remove_all(out);
  write_results(e, records, out);
  std::ifstream md(out / "table.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("Meshers `aft`, hxt (`gmsh-hxt`), `netgen`, `tetgen` on source `box`"),
            std::string::npos);
  EXPECT_NE(text.find("| n | mesher | N_F |"), std::string::npos);
  EXPECT_NE(text.find("| time/N_T (us) | tets/s |"), std::string::npos);
  EXPECT_NE(text.find("| 3 | hxt | 108 |"), std::string::npos);
}

TEST(Experiment, SpreadIsMedianAndExtremes) {
  const Spread s = spread({3, 1, 2, 10});
  EXPECT_EQ(s.median, 2.5);
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 10);
}

TEST(Experiment, RunsAndWritesTheTables) {
  const Experiment e = load_experiment(write_config("run.toml", R"(name = "run"
repeats = 2
[source]
strategy = "box"
n = [1, 2]
[mesher]
strategy = "cgal-mesh3"
cell_size = 0.5
facet_size = 0.5
)"));
  const auto records = run_experiment(e, {});
  ASSERT_EQ(records.size(), 2u);
  for (const RunRecord& r : records) {
    EXPECT_TRUE(r.valid) << r.first_problem;
    EXPECT_GT(r.n_tets, 0u);
    EXPECT_EQ(r.seconds.size(), 2u);
    EXPECT_FALSE(r.surface_kept);
    EXPECT_GT(r.volume_fraction, 0.9);
    EXPECT_LT(r.volume_fraction, 1.1);
  }
  EXPECT_EQ(records[0].n_faces, 12u);
  const fs::path out = fs::temp_directory_path() / "tetfront-test-results";
  fs::remove_all(out);
  const auto files = write_results(e, records, out);
  for (const auto& f : files) EXPECT_GT(fs::file_size(f), 100u) << f;
  std::ifstream md(out / "table.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| n | N_F |"), std::string::npos);
  EXPECT_NE(text.find("## Provenance"), std::string::npos);
  EXPECT_NE(text.find("git commit:"), std::string::npos);
  std::ifstream png(out / "quality.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

TEST(Experiment, WritesStatColumnsTheReferenceAndTheScalingPlot) {
  const Experiment e = load_experiment(write_config("aft_run.toml", R"toml(name = "aft_run"
stat_columns = ["repairs", "no_such_stat"]
[source]
strategy = "box"
n = [2, 3]
[mesher]
strategy = "aft"
coarsening = 1.2
[reference]
title = "a published table"
columns = ["N_F", "N_T", "time/N_T (us)"]
rows = [[48, 50, 200.5], [108, 120, 210]]
)toml"));
  const auto records = run_experiment(e, {});
  ASSERT_EQ(records.size(), 2u);
  for (const RunRecord& r : records) {
    EXPECT_TRUE(r.valid) << r.first_problem;
    EXPECT_TRUE(r.surface_kept);
    EXPECT_EQ(r.stats.count("repairs"), 1u);
  }
  const fs::path out = fs::temp_directory_path() / "tetfront-test-results-aft";
  fs::remove_all(out);
  write_results(e, records, out);
  std::ifstream md(out / "table.md");
  const std::string text((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("| q_min | repairs | no_such_stat |"), std::string::npos);
  EXPECT_NE(text.find("## Reference: a published table"), std::string::npos);
  EXPECT_NE(text.find("| 108 | 120 | 210 |"), std::string::npos);
  EXPECT_TRUE(fs::exists(out / "reference.csv"));
  std::ifstream png(out / "scaling.png", std::ios::binary);
  char magic[4] = {};
  png.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
}

}  // namespace
}  // namespace tetfront
