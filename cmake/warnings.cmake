# phosphor_warnings: every Phosphor target links this; the tree builds clean.
add_library(phosphor_warnings INTERFACE)
target_compile_options(phosphor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor)

if(PHOSPHOR_SANITIZE)
  target_compile_options(phosphor_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(phosphor_warnings INTERFACE -fsanitize=address,undefined)
  # Compiled into each target; only executables' copies are linked (nothing
  # pulls it from a static library).
  target_sources(phosphor_warnings INTERFACE ${CMAKE_SOURCE_DIR}/cmake/sanitizer_options.cpp)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    # GCC 12 reports false -Wmaybe-uninitialized through std::variant's move
    # constructor once ASan instruments it; the Release build keeps the check.
    target_compile_options(phosphor_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()

if(PHOSPHOR_FUZZ)
  # Coverage feedback for libFuzzer in all of Phosphor's code, not only in
  # the fuzz targets; the targets add -fsanitize=fuzzer (which brings main).
  # The test binaries link without libFuzzer: the ASan runtime has empty
  # defaults for the coverage callbacks.
  target_compile_options(phosphor_warnings INTERFACE -fsanitize=fuzzer-no-link)
endif()
