# libFuzzer targets, one per reader users feed by hand, and the command line. Built by
# `./setup.sh --fuzz` into build-asan/ (beside the sanitizer tests, from the
# same objects), run by tools/fuzz.sh.
add_custom_target(phosphor_fuzzers)
function(phosphor_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} phosphor_warnings)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(phosphor_fuzzers ${name})
endfunction()

phosphor_fuzzer(spectrum_csv_fuzzer phosphor_spectral)
phosphor_fuzzer(photometry_fuzzer phosphor_spectral)
phosphor_fuzzer(obj_mesh_fuzzer phosphor_core)
phosphor_fuzzer(scene_fuzzer phosphor_core)
phosphor_fuzzer(command_line_fuzzer phosphor_cli)
phosphor_fuzzer(batch_manifest_fuzzer phosphor_scene nlohmann_json::nlohmann_json fmt::fmt)
target_sources(batch_manifest_fuzzer PRIVATE ${CMAKE_SOURCE_DIR}/tools/batch_manifest.cpp)
