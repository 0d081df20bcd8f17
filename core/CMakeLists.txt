# phosphor_scene: the scene file reader (JSON parameter sets, spectrum, IOR,
# emission and transform values, the scene parser). It depends only on
# phosphor_spectral, GLM and nlohmann-json, so programs and tests that read
# scenes do not load Embree, OpenImageIO or OpenColorIO.
add_library(phosphor_scene STATIC
  emission_value.cpp
  ior_value.cpp
  irradiance_sensor_parser.cpp
  irradiance_sensors.cpp
  name_suggestions.cpp
  param_json.cpp
  param_range.cpp
  param_set.cpp
  scene_inputs.cpp
  scene_objects.cpp
  scene_parser.cpp
  spectrum_value.cpp
  transform_value.cpp
)
target_include_directories(phosphor_scene PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phosphor_scene
  PUBLIC phosphor_spectral phosphor_warnings glm::glm
  PRIVATE nlohmann_json::nlohmann_json)

# phosphor_core: math, the sampler, shapes and OBJ meshes, the Embree scene,
# camera, lights, materials and textures, film, EXR output and progress.
# Embree, OpenImageIO, OpenColorIO, OpenEXR and TBB are linked here, where
# they are used.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/phosphor_version.h @ONLY)

add_library(phosphor_core STATIC
  atomic_file.cpp
  camera.cpp
  color_difference.cpp
  color_preview.cpp
  embree_scene.cpp
  exr_layers.cpp
  exr_output.cpp
  falsecolor_preview.cpp
  film.cpp
  image_metrics.cpp
  lights.cpp
  materials/conductor.cpp
  materials/dielectric.cpp
  materials/diffuse.cpp
  materials/fresnel.cpp
  materials/ior.cpp
  materials/material.cpp
  materials/microfacet.cpp
  materials/parameter_checks.cpp
  materials/texture.cpp
  obj_mesh.cpp
  ocio_files.cpp
  png_output.cpp
  render_progress.cpp
  sampler.cpp
  scene.cpp
  shape_builder.cpp
  version.cpp
)
target_include_directories(phosphor_core PUBLIC
  ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(phosphor_core
  PUBLIC phosphor_scene phosphor_spectral phosphor_warnings glm::glm TBB::tbb
  PRIVATE embree tinyobjloader::tinyobjloader PkgConfig::OIIO PkgConfig::OCIO OpenEXR::OpenEXR Imath::Imath fmt::fmt)
