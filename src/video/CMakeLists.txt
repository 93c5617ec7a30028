# Video clips from rendered frames through Debian's ffmpeg as a subprocess (docs/FARM.md "Clips").
# Display pixels come from image/ (the PNG quantisation); no libav* linking.
iat_add_module(video
  SOURCES subprocess.cpp clip_encoder.cpp
  DEPS iamatree::image iamatree::core
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
