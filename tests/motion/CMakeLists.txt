# Suites for src/motion/, one per part (iat_motion_bvh_tests, iat_motion_synth_tests, iat_motion_c3d_tests).
include(bvh.cmake OPTIONAL)
include(synth.cmake OPTIONAL)
include(c3d.cmake OPTIONAL)
