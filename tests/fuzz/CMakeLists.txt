# libFuzzer targets (configure with -DIAT_FUZZ=ON and clang); see tools/fuzz.sh
