# Link-time optimisation of the renderer (GCC Release builds). Inlining
# across files (the path tracer into the materials, lights, scene and
# sampler) takes 4 % off a sample's instructions and 3–5 % off its
# fastest wall time (docs/performance.md, "Link-time optimisation");
# images are bit-identical,
# since without -ffast-math and FMA the arithmetic is the same.
#
# Every object carries both its intermediate code and machine code
# (-ffat-lto-objects): only `phosphor` links with -flto, and the test
# binaries and tools link the machine code as before, so the many test
# executables do not each optimise the whole program again.
option(PHOSPHOR_LTO "Link the phosphor executable with link-time optimisation (GCC, Release)" ON)

set(PHOSPHOR_LTO_ACTIVE OFF)
if(PHOSPHOR_LTO AND CMAKE_BUILD_TYPE STREQUAL "Release" AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU"
   AND NOT PHOSPHOR_SANITIZE)
  include(CheckIPOSupported)
  check_ipo_supported(RESULT ipo_supported OUTPUT ipo_output LANGUAGES CXX)
  if(ipo_supported)
    set(PHOSPHOR_LTO_ACTIVE ON)
    add_compile_options(-flto=auto -ffat-lto-objects)
    # GCC's linker plugin optimises any link that sees the intermediate
    # code, -flto or not, unless the link says -fno-lto; a -fno-lto anywhere
    # on a link line turns the plugin off. So every link but the optimised
    # one says it.
    add_link_options($<$<NOT:$<BOOL:$<TARGET_PROPERTY:PHOSPHOR_LINK_OPTIMISED>>>:-fno-lto>)
  else()
    message(STATUS "Link-time optimisation not supported here: ${ipo_output}")
  endif()
elseif(PHOSPHOR_LTO)
  # Said, so that a timing taken from such a build is not mistaken for the
  # shipped binary's.
  message(STATUS "PHOSPHOR_LTO is on but inactive: it applies to GCC Release builds without sanitizers "
                 "(here ${CMAKE_CXX_COMPILER_ID} ${CMAKE_BUILD_TYPE})")
endif()

# GCC 12 reports false -Wrestrict warnings inside std::string once it
# inlines across files (GCC bugzilla 105329 and duplicates); the optimised
# link omits them.
function(phosphor_link_optimised target)
  if(PHOSPHOR_LTO_ACTIVE)
    set_target_properties(${target} PROPERTIES PHOSPHOR_LINK_OPTIMISED ON)
    target_link_options(${target} PRIVATE -flto=auto -Wno-restrict)
  endif()
endfunction()
