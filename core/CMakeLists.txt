# phosphor_core: math, the Embree device (and, with the renderer core, the
# scene, camera, materials, lights, film and threads). Embree, OpenImageIO,
# OpenColorIO, OpenEXR and TBB are linked here, where they are used.
configure_file(version.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/core/phosphor_version.h @ONLY)

add_library(phosphor_core STATIC
  embree_device.cpp
  materials/conductor.cpp
  materials/dielectric.cpp
  materials/diffuse.cpp
  materials/fresnel.cpp
  materials/ior.cpp
  materials/material.cpp
  materials/microfacet.cpp
  materials/parameter_checks.cpp
  version.cpp
)
target_include_directories(phosphor_core PUBLIC
  ${CMAKE_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(phosphor_core
  PUBLIC phosphor_spectral phosphor_warnings glm::glm TBB::tbb
  PRIVATE embree PkgConfig::OIIO PkgConfig::OCIO OpenEXR::OpenEXR Imath::Imath)
