# libFuzzer targets, built only in the clang fuzz build (-DIAT_FUZZ=ON; see tools/fuzz.sh).
# Binaries land in build/fuzz/fuzz/fuzz_<name>; seed corpora live in tests/fuzz/corpus/<name>/.
function(iat_add_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE iamatree::motion)
  target_compile_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()
# The libraries the fuzzers link must be instrumented too (coverage + sanitizers).
# libFuzzer target over the BVH parser + FK + roles (parse_bvh from a memory buffer).
iat_add_fuzzer(bvh)
# C3D reader fuzzer: parse_c3d + conversion to a Motion (marker sets, gap filling).
iat_add_fuzzer(c3d)
