# One target per layer; each links only to the layers below it.
add_subdirectory(mesh)
add_subdirectory(subdivision)
add_subdirectory(geometry)
add_subdirectory(model)
add_subdirectory(assembly)
add_subdirectory(integrators)
add_subdirectory(io)
add_subdirectory(simulation)
