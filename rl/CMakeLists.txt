# rl/: reinforcement learning (the seed's section III) on top of the run core: the A1 environment, its
# observations, actions and rewards, the vectorised environment (gaitsweep_rl), and the learners on Debian's
# LibTorch, built when found (gaitsweep_learn: PPO, SAC, their training). Torch stays inside rl/learn/ppo.cpp,
# rl/learn/sac.cpp and rl/learn/training_setup.cpp (through rl/learn/torch_support.hpp).
add_library(gaitsweep_rl
  rewards.cpp
  observation.cpp
  action_space.cpp
  env_config.cpp
  a1_env.cpp
  a1_vector_env.cpp
  learn/advantage.cpp
  learn/learner_settings.cpp
  learn/play_episode.cpp)
target_link_libraries(gaitsweep_rl PUBLIC gaitsweep_engine)
gaitsweep_precompile(gaitsweep_rl <nlohmann/json.hpp>)

if(Torch_FOUND)
  add_library(gaitsweep_learn learn/ppo.cpp learn/sac.cpp learn/training_setup.cpp)
  target_link_libraries(gaitsweep_learn PUBLIC gaitsweep_rl ${TORCH_LIBRARIES})
  target_compile_definitions(gaitsweep_learn PUBLIC GAITSWEEP_HAVE_TORCH=1)
  message(STATUS "gaitsweep: LibTorch ${Torch_VERSION} found; building the learners (gaitsweep train)")
endif()
