# phosphor_warnings: every Phosphor target links this; the tree builds clean.
add_library(phosphor_warnings INTERFACE)
target_compile_options(phosphor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor)

if(PHOSPHOR_SANITIZE)
  target_compile_options(phosphor_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined
    # GCC 12 reports false -Wmaybe-uninitialized through std::variant's move
    # constructor once ASan instruments it; the Release build keeps the check.
    -Wno-maybe-uninitialized)
  target_link_options(phosphor_warnings INTERFACE -fsanitize=address,undefined)
endif()
