# phosphor_core, the render core: the traceable Scene built from a
# SceneDescription, the sampler, shapes and OBJ meshes, the Embree scene,
# camera, lights, materials/ (BSDFs, IOR, textures), film, the OCIO
# config's LUT checks (for textures and core/output/).
# Embree, TBB and (for textures) OpenImageIO and OpenColorIO are linked
# here, where they are used.
add_library(phosphor_core STATIC
  camera.cpp
  embree_scene.cpp
  film.cpp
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
  shared/ocio_files.cpp
  sampler.cpp
  scene.cpp
  shape_builder.cpp
)
target_include_directories(phosphor_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phosphor_core
  PUBLIC phosphor_scene phosphor_spectral phosphor_warnings glm::glm TBB::tbb
  PRIVATE embree tinyobjloader::tinyobjloader PkgConfig::OIIO PkgConfig::OCIO)
