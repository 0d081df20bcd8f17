# phosphor_integrators: the spectral path tracer (integrators/path/) and
# the path-reuse integrator (integrators/reuse/) (DESIGN.md §§3-4). The wavelength sampler
# is a parameter of the tracer, so hero and continuous MIS share one path.
add_library(phosphor_integrators STATIC
  path/path_integrator.cpp
  path/path_tracer.cpp
  path/path_walk.cpp
  path/roulette_boost.cpp
  irradiance/irradiance_measurement.cpp
  irradiance/irradiance_merge.cpp
  irradiance/irradiance_report.cpp
  reuse/reuse_block.cpp
  reuse/reuse_integrator.cpp
  reuse/reuse_vertices.cpp
  job/render_job.cpp
  wavelength_samplers.cpp
)
target_include_directories(phosphor_integrators PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phosphor_integrators PUBLIC phosphor_core phosphor_output TBB::tbb PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
