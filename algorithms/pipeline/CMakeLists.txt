# Stage interfaces, the registry of named strategies, config files -> experiments, the runner
# and the result tables. The only place that knows strategy names and the config format.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _build_type)
set(TETFRONT_EFFECTIVE_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_build_type}}")
string(STRIP "${TETFRONT_EFFECTIVE_CXX_FLAGS}" TETFRONT_EFFECTIVE_CXX_FLAGS)
configure_file(build_info.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/tetfront/pipeline/build_info.hpp @ONLY)

add_library(tetfront_pipeline
  src/params.cpp
  src/registry.cpp
  src/experiment.cpp
  src/runner.cpp
  src/results.cpp
)
add_library(tetfront::pipeline ALIAS tetfront_pipeline)
target_include_directories(tetfront_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
                                             PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(tetfront_pipeline PUBLIC tetfront_mesh tetfront_surface tetfront_volume
                                        PRIVATE tomlplusplus::tomlplusplus)
# -Wno-restrict: GCC 12 at -O3 warns falsely inside std::string concatenation (GCC PR 105329).
target_compile_options(tetfront_pipeline PRIVATE -Wall -Wextra -Wno-restrict)
