# Warnings as an INTERFACE target every project target links (pbrt style).
add_library(iat_warnings INTERFACE)
target_compile_options(iat_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-unused-parameter)
if(IAT_WARNINGS_AS_ERRORS)
  target_compile_options(iat_warnings INTERFACE -Werror)
endif()
# No fast-math, no -march=native: frames must match across machines. FMA contraction off so
# results do not depend on whether the compiler fused a multiply-add.
add_compile_options(-ffp-contract=off)
if(IAT_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
