# sim/: the headless physics worlds. The only library that includes Bullet (and MuJoCo); its headers expose
# Eigen and std types only.

# The shipped model is embedded in the library so the binary needs no data files at run time.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/models/a1.urdf GAITSWEEP_A1_URDF)
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/embedded_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/models/a1.urdf)

# pkg-config's tinyxml (urdfdom's own XML parser, Debian libtinyxml-dev) for the checks of sim/urdf_checks.cpp.
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET tinyxml)

# The model and its self-collision analysis, without the worlds: what the build runs to analyse the shipped
# model once (self_collision_table), so that no process spends the ~0.15 s.
add_library(gaitsweep_sim_model STATIC
  a1_model.cpp
  urdf_checks.cpp
  bullet_shapes.cpp
  self_collision.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp)
target_include_directories(gaitsweep_sim_model PUBLIC ${GAITSWEEP_SOURCE_DIR})
target_link_libraries(gaitsweep_sim_model PUBLIC Eigen3::Eigen PRIVATE PkgConfig::BULLET PkgConfig::URDFDOM
                                                                  PkgConfig::TINYXML)

add_executable(self_collision_table self_collision_table.cpp)
target_link_libraries(self_collision_table PRIVATE gaitsweep_sim_model)
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/embedded_self_collision.cpp
  COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=0 $<TARGET_FILE:self_collision_table>
          ${CMAKE_CURRENT_BINARY_DIR}/embedded_self_collision.cpp
  DEPENDS self_collision_table
  COMMENT "Analysing the shipped model's self-collision pairs")

add_library(gaitsweep_sim
  load_model.cpp
  world_config.cpp
  physics_world.cpp
  bullet_world.cpp
  world_factory.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/embedded_self_collision.cpp)
target_link_libraries(gaitsweep_sim PUBLIC gaitsweep_sim_model Eigen3::Eigen PRIVATE PkgConfig::BULLET)
gaitsweep_precompile(gaitsweep_sim)

# The MuJoCo backend (Debian's libmujoco-dev), built in when found.
find_package(mujoco QUIET)
if(mujoco_FOUND)
  target_sources(gaitsweep_sim PRIVATE mujoco/mujoco_world.cpp)
  target_link_libraries(gaitsweep_sim PRIVATE mujoco::mujoco)
  target_compile_definitions(gaitsweep_sim PRIVATE GAITSWEEP_HAVE_MUJOCO=1)
  message(STATUS "gaitsweep: MuJoCo ${mujoco_VERSION} found; building the mujoco backend")
endif()
