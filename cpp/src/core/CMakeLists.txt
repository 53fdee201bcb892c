# Sources of the core area: errors, spatial math, environment. No third-party library but Eigen.
target_sources(floatdock_core PRIVATE
  environment.cpp
  errors.cpp
  pose.cpp
  quaternion_kinematics.cpp
  rotation.cpp
  wrench.cpp)
