# Helpers of `analyze` and `calibrate` (shared loading and analysis options).
target_sources(iamatree PRIVATE descriptor_cli.cpp)
