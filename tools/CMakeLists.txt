# The command-line program: the commands as a library (the command-line
# fuzz target links it too), and main.
add_library(phosphor_cli STATIC
  batch_command.cpp
  batch_inputs.cpp
  batch_jobs.cpp
  batch_manifest.cpp
  batch_report.cpp
  batch_swatches.cpp
  batch_slurm.cpp
  builtin_catalog.cpp
  color_difference.cpp
  command_limits.cpp
  command_line.cpp
  compare_command.cpp
  image_metrics.cpp
  input_image.cpp
  measure_command.cpp
  merge_command.cpp
  output_paths.cpp
  photometry_info.cpp
  preview_from_exr.cpp
  relight_command.cpp
  render_command.cpp
  resume_render.cpp
  settings_flags.cpp
  spectrum_commands.cpp
)
target_include_directories(phosphor_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(phosphor_cli PUBLIC phosphor_integrators phosphor_output phosphor_core CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json
  PRIVATE OpenEXR::OpenEXR)
add_executable(phosphor phosphor_main.cpp)
target_link_libraries(phosphor PRIVATE phosphor_cli)
phosphor_link_optimised(phosphor)
install(TARGETS phosphor RUNTIME DESTINATION bin)

# Embree's single-ray, stream and packet queries on a scene's wavefronts
# (issue 19): a benchmark, not installed.
add_executable(phosphor_ray_bench ray_bench.cpp)
target_link_libraries(phosphor_ray_bench PRIVATE phosphor_cli embree)
# The cost of a path's wavelength tuple, one lane at a time or in lockstep.
add_executable(phosphor_wavelength_bench wavelength_bench.cpp)
target_link_libraries(phosphor_wavelength_bench PRIVATE phosphor_cli)
