# gaits/: pure math on Eigen — CPG, gaits, foot mappings, leg kinematics, PD and VMC. No Bullet, no I/O.
add_library(gaitsweep_gaits
  gait.cpp
  hopf.cpp
  foot_mapping.cpp
  leg_kinematics.cpp
  pd_control.cpp
  vmc.cpp
  field.cpp
  gait_params.cpp
  cpg_controller.cpp
  gait_schedule.cpp)
target_include_directories(gaitsweep_gaits PUBLIC ${GAITSWEEP_SOURCE_DIR})
target_link_libraries(gaitsweep_gaits PUBLIC Eigen3::Eigen)
gaitsweep_precompile(gaitsweep_gaits)
