# One library target per folder, in dependency order.
add_subdirectory(mesh)
