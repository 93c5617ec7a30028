# bench/noise_at_equal_time.sh and bench/cycles_anchor.sh (docs/PERFORMANCE.md, "Noise at equal
# time"): the anchor frame at any spp/seed, and an image RMSE tool.
add_executable(anchor_spp anchor_spp.cpp)
target_include_directories(anchor_spp PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/bench)
target_link_libraries(anchor_spp PRIVATE iamatree::render_path iamatree::image iamatree::scene iat_warnings)
add_executable(image_rmse image_rmse.cpp)
target_include_directories(image_rmse PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(image_rmse PRIVATE iamatree::image iat_warnings)
set_target_properties(anchor_spp image_rmse PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
