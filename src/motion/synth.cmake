# Demo performer (`iamatree synth`) and the BVH writer it uses.
target_sources(iat_motion PRIVATE
  bvh_writer.cpp
  synth/skeleton.cpp
  synth/scenario.cpp
  synth/emotion_style.cpp
  synth/performer.cpp)
