# phosphor_output: what writes or shows a render's results. The EXR layers
# (OCIO colour, XYZ, sensor channels) and writer, the OCIO and false-colour
# PNG previews, the progress line, and the versions stamped into every
# image. OpenColorIO, OpenEXR (the EXRs) and libpng (the previews) are
# linked here; the false-colour maps and text come from OpenImageIO through
# core/render/shared/image_library.h.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/output/phosphor_version.h @ONLY)

add_library(phosphor_output STATIC
  camera_matrices.cpp
  color_preview.cpp
  exr_rgb_space.cpp
  exr_file.cpp
  exr_layers.cpp
  exr_output.cpp
  falsecolor_preview.cpp
  grid_overlay.cpp
  image_metadata.cpp
  ocio_roles.cpp
  png_output.cpp
  render_progress.cpp
  version.cpp
)
target_include_directories(phosphor_output PUBLIC ${CMAKE_SOURCE_DIR}
  PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(phosphor_output
  PUBLIC phosphor_core phosphor_warnings
  PRIVATE PkgConfig::OCIO OpenEXR::OpenEXR Imath::Imath PNG::PNG fmt::fmt)
