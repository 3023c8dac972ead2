# sim/: the headless Bullet world. The only library that includes Bullet; its headers expose Eigen and std types only.

# The shipped model is embedded in the library so the binary needs no data files at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/models/a1.urdf GAITSWEEP_A1_URDF)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/embedded_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/a1.urdf)

add_library(gaitsweep_sim
  a1_model.cpp
  bullet_shapes.cpp
  world.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp)
target_include_directories(gaitsweep_sim PUBLIC ${GAITSWEEP_SOURCE_DIR})
target_link_libraries(gaitsweep_sim PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM)
