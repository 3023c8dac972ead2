# sim/: the headless physics worlds. The only library that includes Bullet (and MuJoCo); its headers expose
# Eigen and std types only.

# The shipped model is embedded in the library so the binary needs no data files at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/models/a1.urdf GAITSWEEP_A1_URDF)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/embedded_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/a1.urdf)

add_library(gaitsweep_sim
  a1_model.cpp
  urdf_checks.cpp
  bullet_shapes.cpp
  self_collision.cpp
  world_config.cpp
  physics_world.cpp
  bullet_world.cpp
  world_factory.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp)
target_include_directories(gaitsweep_sim PUBLIC ${GAITSWEEP_SOURCE_DIR})
# tinyxml (urdfdom's own XML parser, Debian libtinyxml-dev) for the checks of sim/urdf_checks.cpp.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)
target_link_libraries(gaitsweep_sim PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM PkgConfig::TINYXML)
gaitsweep_precompile(gaitsweep_sim)

# The MuJoCo backend (Debian's libmujoco-dev), built in when found.
find_package(mujoco QUIET)
if(mujoco_FOUND)
  target_sources(gaitsweep_sim PRIVATE mujoco/mujoco_world.cpp)
  target_link_libraries(gaitsweep_sim PRIVATE mujoco::mujoco)
  target_compile_definitions(gaitsweep_sim PRIVATE GAITSWEEP_HAVE_MUJOCO=1)
  message(STATUS "gaitsweep: MuJoCo ${mujoco_VERSION} found; building the mujoco backend")
endif()
