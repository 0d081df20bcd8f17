# phosphor_spectral: the bottom library. Spectrum tables and their exact
# integrals, the CSV reader, wavelength distributions, sensors, colorimetry,
# the built-in data catalogue, luminaire photometry (IES, EULUMDAT: photometry/), blackbodies and RGB upsampling for input colours;
# and what every layer above uses to touch files and print: inputs read with
# checks, outputs written whole (atomic_file), the data folder and OCIO config
# lookup, text helpers. Depends on nothing but the standard library.
add_library(phosphor_spectral STATIC
  alpha_opic.cpp
  atomic_file.cpp
  blackbody.cpp
  colorimetry.cpp
  data_directory.cpp
  input_files.cpp
  photometry/eulumdat_file.cpp
  photometry/ies_file.cpp
  photometry/numbered_lines.cpp
  photometry/photometric_file.cpp
  photometry/photometric_table.cpp
  piecewise_quadratic_distribution.cpp
  piecewise_quadratic_four_lanes.cpp
  rgb_color_space.cpp
  rgb_upsampling.cpp
  sensor.cpp
  spectrum_catalog.cpp
  spectrum_csv.cpp
  spectrum_integral.cpp
  spectrum_table.cpp
  spectrum_table_lanes.cpp
  reradiation_matrix.cpp
  stokes_emission.cpp
  table_rules.cpp
  text.cpp
  srgb_basis.cpp
  wavelength_distribution.cpp
)
target_include_directories(phosphor_spectral PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(phosphor_spectral PRIVATE
  PHOSPHOR_SOURCE_DATA_DIR="${PHOSPHOR_SOURCE_DATA_DIR}")
target_compile_definitions(phosphor_spectral PUBLIC PHOSPHOR_LANES=${PHOSPHOR_LANES})
target_link_libraries(phosphor_spectral PUBLIC phosphor_warnings)
# The lanes' inversion passes 32-byte vectors between always-inlined
# helpers; GCC's note on their ABI (which changes nothing here) is not an
# error. Its lanes must equal a lone double bit for bit, so no multiply and
# add may fuse, whatever instruction set a function is compiled for.
set_source_files_properties(piecewise_quadratic_distribution.cpp piecewise_quadratic_four_lanes.cpp spectrum_table_lanes.cpp PROPERTIES
  COMPILE_OPTIONS "-Wno-psabi;-ffp-contract=off")
