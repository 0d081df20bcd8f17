# The core in three layers, each a folder and a library, each including
# only the ones before it: scene/ (phosphor_scene, the scene file reader),
# render/ (phosphor_core, the traceable scene and what paths are made of),
# output/ (phosphor_output, images and previews of the results). math.h,
# here, is the one header that includes GLM; every layer uses it.
add_subdirectory(scene)
add_subdirectory(render)
add_subdirectory(output)
