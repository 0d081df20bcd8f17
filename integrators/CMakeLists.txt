# phosphor_integrators: the spectral path tracer and the path-reuse integrator
# (DESIGN.md §§3-4), one folder each under integrators/<name>/. They arrive
# with the renderer core; until then this target only carries the dependency
# on phosphor_core so that tools/ links the final layering already.
add_library(phosphor_integrators INTERFACE)
target_link_libraries(phosphor_integrators INTERFACE phosphor_core)
