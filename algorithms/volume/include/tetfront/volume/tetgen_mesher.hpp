// TetGen as a comparison mesher: Debian's `tetgen` program (1.5) run on the input written as a
// .smesh file in a private temporary folder. With -Y (the default switches have it) the input
// surface is kept; the result is checked to be bounded by exactly the input's triangles.
#pragma once

#include <string>

#include "tetfront/volume/result.hpp"

namespace tetfront {

struct TetgenOptions {
  std::string binary;                ///< the program; empty: `tetgen` on PATH
  std::string switches = "-pYq1.4Q"; ///< one argument: '-', then TetGen's switches, with p
};

/// Throws std::invalid_argument unless `switches` is one word: '-', then TetGen's switches,
/// with 'p' and without 'N' or 'E' (which suppress the output read back).
void check_tetgen_switches(const std::string& switches);

/// The program that will run: `binary` if it has a slash, else the first executable of that
/// name (`tetgen` if empty) on PATH. Throws std::runtime_error if there is none.
std::string tetgen_program(const std::string& binary);

/// Meshes the volume bounded by a closed, outward surface. Throws std::invalid_argument for a
/// bad surface or switches, std::runtime_error when the program is missing or fails (with its
/// exit status or signal and its output).
VolumeResult mesh_tetgen(const TriangleSoup& surface, const TetgenOptions& options);

}  // namespace tetfront
