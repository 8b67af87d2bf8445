# The `tetfront` command: subcommands over the libraries.
add_executable(tetfront
  main.cpp
  cmd_selftest.cpp
  cmd_predicates.cpp
  cmd_info.cpp
  cmd_check.cpp
  cmd_mesh.cpp
  cmd_run.cpp
  cmd_surface.cpp
)
target_include_directories(tetfront PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tetfront PRIVATE tetfront_pipeline tetfront_kernel tetfront_kernel_check
                      Boost::program_options)
target_compile_options(tetfront PRIVATE -Wall -Wextra)
