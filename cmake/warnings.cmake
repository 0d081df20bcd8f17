# phosphor_warnings: every Phosphor target links this; the tree builds clean.
add_library(phosphor_warnings INTERFACE)
target_compile_options(phosphor_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wconversion-null -Wno-sign-conversion)

if(PHOSPHOR_SANITIZE)
  target_compile_options(phosphor_warnings INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(phosphor_warnings INTERFACE -fsanitize=address,undefined)
endif()
