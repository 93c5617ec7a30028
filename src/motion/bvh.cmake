# BVH part of the motion module: reader, forward kinematics, roles, units, resampling, CoM,
# and load_motion() (dispatch by extension).
target_sources(iat_motion PRIVATE
  bvh_reader.cpp
  forward_kinematics.cpp
  role_map.cpp
  units.cpp
  bvh_motion.cpp
  resample.cpp
  center_of_mass.cpp
  load_motion.cpp)
