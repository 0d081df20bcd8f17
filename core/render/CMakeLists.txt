# phosphor_core, the render core: the traceable Scene built from a
# SceneDescription, the sampler, shapes and OBJ meshes, the Embree scene,
# camera, lights, materials/ (BSDFs, IOR, textures), film, the OCIO
# config's LUT checks (for textures and core/output/).
# Embree, TBB and (for textures) OpenColorIO are linked here, where they
# are used; OpenImageIO only into the module libphosphor_oiio.so, which
# shared/image_library.cpp loads when a texture, false colour or text is
# first needed (shared/image_library.h).
add_library(phosphor_core STATIC
  camera.cpp
  embree_scene.cpp
  film.cpp
  lights.cpp
  materials/conductor.cpp
  materials/dielectric.cpp
  materials/diffuse.cpp
  materials/fluorescence.cpp
  materials/fresnel.cpp
  materials/ior.cpp
  materials/material.cpp
  materials/microfacet.cpp
  materials/parameter_checks.cpp
  materials/texture.cpp
  obj_mesh.cpp
  shared/image_library.cpp
  shared/ocio_files.cpp
  sampler.cpp
  scene.cpp
  shape_builder.cpp
)
# GCC and Clang warn that a 256-bit vector argument is passed differently
# without AVX. No call in the sampler passes one: every function taking one
# is always inlined into the function of its instruction set.
set_source_files_properties(sampler.cpp PROPERTIES COMPILE_OPTIONS -Wno-psabi)
target_include_directories(phosphor_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(phosphor_core
  PUBLIC phosphor_scene phosphor_spectral phosphor_warnings glm::glm TBB::tbb
  PRIVATE embree tinyobjloader::tinyobjloader PkgConfig::OCIO ${CMAKE_DL_LIBS})

# The OpenImageIO module, beside the executables (image_library.cpp looks
# there, then in the installed lib/phosphor/).
add_library(phosphor_oiio MODULE shared/oiio_module.cpp)
target_include_directories(phosphor_oiio PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(phosphor_oiio PRIVATE PkgConfig::OIIO phosphor_warnings)
set_target_properties(phosphor_oiio PROPERTIES PREFIX "lib" LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_dependencies(phosphor_core phosphor_oiio)
install(TARGETS phosphor_oiio LIBRARY DESTINATION lib/phosphor)
