# The farm round trip on a private single-node Slurm (tests/farm/slurm_roundtrip_test.sh). It
# skips (exit 77) only where Slurm or munge cannot be installed or started.
add_test(NAME farm.slurm_roundtrip
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_roundtrip_test.sh $<TARGET_FILE:iamatree>
          ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/test-tmp)
set_tests_properties(farm.slurm_roundtrip PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600
  RUN_SERIAL TRUE LABELS "farm;slow")
