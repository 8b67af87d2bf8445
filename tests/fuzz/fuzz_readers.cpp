// libFuzzer target of the file readers: the input bytes, saved as a file of every format read,
// go through read_surface (and read_volume for .mesh and .msh). An IoError is the expected answer
// to garbage; any other exception, a crash, a sanitizer report, a hang or a huge allocation is a
// bug. Built only with -DTETFRONT_FUZZ=ON and clang (tests/mesh/io_tests.cmake); run it with
// scripts/fuzz-readers.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>

#include "tetfront/mesh/io.hpp"

namespace {

namespace fs = std::filesystem;

constexpr const char* kExtensions[] = {".off", ".stl", ".obj", ".ply", ".mesh", ".msh", ".frt"};

// One folder per fuzzing process, holding "input" and a link to it per extension, so each
// input is written once and read through every extension. A harness may keep state: the
// readers under test get none.
struct Scratch {
  fs::path dir;
  fs::path input;
  Scratch() {
    dir = fs::temp_directory_path() / ("tetfront_fuzz_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    input = dir / "input";
    for (const char* ext : kExtensions) {
      std::error_code ec;
      fs::remove(dir / (std::string("input") + ext), ec);
      fs::create_symlink("input", dir / (std::string("input") + ext));
    }
  }
  ~Scratch() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

Scratch& scratch() {
  static Scratch s;
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  Scratch& s = scratch();
  std::FILE* f = std::fopen(s.input.c_str(), "wb");
  if (f == nullptr) std::abort();  // the harness itself is broken
  if (size > 0 && std::fwrite(data, 1, size, f) != size) std::abort();
  if (std::fclose(f) != 0) std::abort();
  for (const char* ext : kExtensions) {
    const fs::path file = s.dir / (std::string("input") + ext);
    try {
      const tetfront::TriangleSoup soup = tetfront::read_surface(file);
      // What a reader returns must be usable: every index in range.
      for (const auto& t : soup.triangles)
        for (auto v : t.v)
          if (v.index() >= soup.points.size()) std::abort();
    } catch (const tetfront::IoError&) {
    }
    const std::string e = ext;
    if (e != ".mesh" && e != ".msh") continue;
    try {
      const tetfront::TetMesh m = tetfront::read_volume(file);
      if (m.region.size() != m.tets.size()) std::abort();
      for (const auto& t : m.tets)
        for (auto v : t)
          if (v.index() >= m.points.size()) std::abort();
    } catch (const tetfront::IoError&) {
    }
  }
  return 0;
}
