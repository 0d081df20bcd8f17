# phosphor_scene: the scene file reader. params/ holds the parameter sets
# (JSON with file:line, typed getters, ranges, "did you mean"); this folder
# the values built on them (spectrum, IOR, emission, transform), the sensors
# block, the parser and the SceneDescription it fills. It depends only on
# phosphor_spectral, GLM and nlohmann-json, so programs and tests that read
# scenes do not load Embree, OpenImageIO or OpenColorIO.
add_library(phosphor_scene STATIC
  params/name_suggestions.cpp
  params/param_json.cpp
  params/param_range.cpp
  params/param_set.cpp
  emission_value.cpp
  ior_value.cpp
  irradiance_sensor_parser.cpp
  irradiance_sensors.cpp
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
