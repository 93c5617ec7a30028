# C3D reader fuzzer: parse_c3d + conversion to a Motion (marker sets, gap filling).
iat_add_fuzzer(c3d)
