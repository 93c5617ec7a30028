# libFuzzer target over the BVH parser + FK + roles (parse_bvh from a memory buffer).
iat_add_fuzzer(bvh)
