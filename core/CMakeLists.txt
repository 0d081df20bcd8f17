# phosphor_core: math, the Embree device (and, with the renderer core, the
# scene, camera, materials, lights, film and threads). Embree, OpenImageIO,
# OpenColorIO, OpenEXR and TBB are linked here, where they are used.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/phosphor_version.h @ONLY)

add_library(phosphor_core STATIC
  embree_device.cpp
  emission_value.cpp
  ior_value.cpp
  name_suggestions.cpp
  param_json.cpp
  param_range.cpp
  param_set.cpp
  scene_objects.cpp
  scene_parser.cpp
  spectrum_value.cpp
  transform_value.cpp
  version.cpp
)
target_include_directories(phosphor_core PUBLIC
  ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(phosphor_core
  PUBLIC phosphor_spectral phosphor_warnings glm::glm TBB::tbb
  PRIVATE nlohmann_json::nlohmann_json embree PkgConfig::OIIO PkgConfig::OCIO OpenEXR::OpenEXR Imath::Imath)
