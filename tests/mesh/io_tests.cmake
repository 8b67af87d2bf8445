# File-format round trips through programs other than tetfront (meshio, the gmsh binary), and
# the fuzz target of the readers. Included from tests/CMakeLists.txt (directory scope: tests/).

# Writes the labelled cube in every format (build/bin/io_roundtrip_writer OUTDIR).
add_executable(io_roundtrip_writer mesh/io_roundtrip_writer.cpp)
target_link_libraries(io_roundtrip_writer PRIVATE tetfront_mesh tetfront_kernel)
target_compile_options(io_roundtrip_writer PRIVATE -Wall -Wextra)

# The round trips: write every format, read it back with meshio (exact float64 coordinates,
# cell data per format) and with the gmsh binary. Run with Debian's python3, which has meshio;
# a missing meshio, gmsh or python fails these tests rather than skipping them.
set(TETFRONT_SYSTEM_PYTHON /usr/bin/python3 CACHE FILEPATH "Python 3 with Debian's python3-meshio")
find_program(TETFRONT_GMSH gmsh)
if(NOT TETFRONT_GMSH)
  set(TETFRONT_GMSH gmsh)  # the check script then fails with "gmsh not found"
endif()
set(_io_rt_dir ${CMAKE_CURRENT_BINARY_DIR}/io_roundtrip)
add_test(NAME io_roundtrip_write COMMAND io_roundtrip_writer ${_io_rt_dir})  # rewrites every file
add_test(NAME io_roundtrip_meshio
         COMMAND ${TETFRONT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mesh/check_io_meshio.py ${_io_rt_dir})
add_test(NAME io_roundtrip_gmsh
         COMMAND ${TETFRONT_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/mesh/check_io_gmsh.py
                 ${TETFRONT_GMSH} ${_io_rt_dir})
set_tests_properties(io_roundtrip_write PROPERTIES FIXTURES_SETUP io_roundtrip TIMEOUT 20)
set_tests_properties(io_roundtrip_meshio io_roundtrip_gmsh PROPERTIES FIXTURES_REQUIRED io_roundtrip TIMEOUT 30)

# The libFuzzer target of the readers: clang only, in its own build folder (scripts/fuzz-readers
# configures build-fuzz/). The reader sources are compiled into it with the sanitizers, rather
# than linking tetfront_mesh, which is built without them; the readers need nothing else.
option(TETFRONT_FUZZ "Build the fuzz_readers libFuzzer target (needs clang++-14)" OFF)
if(TETFRONT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TETFRONT_FUZZ needs clang: configure with -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  set(_mesh ${PROJECT_SOURCE_DIR}/algorithms/mesh)
  add_executable(fuzz_readers fuzz/fuzz_readers.cpp ${_mesh}/src/io_read.cpp)
  target_include_directories(fuzz_readers PRIVATE ${_mesh}/include ${PROJECT_SOURCE_DIR}/kernel/include)
  set(_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
  target_compile_options(fuzz_readers PRIVATE ${_fuzz_flags} -fno-omit-frame-pointer -g -Wall -Wextra)
  target_link_options(fuzz_readers PRIVATE ${_fuzz_flags})
  # Replays the seeds and every bad file (fuzz finds included) once, without fuzzing.
  add_test(NAME fuzz_readers_replay
           COMMAND fuzz_readers -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/data/io/bad
                   ${CMAKE_CURRENT_SOURCE_DIR}/data/io/good ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/off
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/stl ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/obj
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/ply ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/mesh
                   ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/msh ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/frt)
  set_tests_properties(fuzz_readers_replay PROPERTIES TIMEOUT 60)
endif()
