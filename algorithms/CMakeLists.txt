# One library target per folder, in dependency order.
add_subdirectory(mesh)
add_subdirectory(spatial)
add_subdirectory(surface)
add_subdirectory(improve)
add_subdirectory(pipeline)
add_subdirectory(volume)
