# The command-line program.
add_executable(phosphor
  batch_command.cpp
  batch_inputs.cpp
  batch_manifest.cpp
  compare_command.cpp
  input_image.cpp
  measure_command.cpp
  merge_command.cpp
  phosphor_main.cpp
  preview_from_exr.cpp
  render_command.cpp
  resume_render.cpp
  spectrum_commands.cpp
)
target_link_libraries(phosphor PRIVATE phosphor_integrators phosphor_core CLI11::CLI11 fmt::fmt
  nlohmann_json::nlohmann_json
  PkgConfig::OIIO)
install(TARGETS phosphor RUNTIME DESTINATION bin)
