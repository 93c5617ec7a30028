# C3D part of the motion module (owned by the C3D work; see c3d_motion.h).
target_sources(iat_motion PRIVATE c3d_motion.cpp)
