# render/: solver state -> VTK data, files and pictures (issue 5).
# An empty interface target for now so that app/ can already link it.
add_library(bubblebed_render INTERFACE)
target_link_libraries(bubblebed_render INTERFACE bubblebed_solver)
