add_library(planbench_learners
  registry.cc
  common/convergence.cc common/convergence_params.cc common/exploration.cc common/schedule.cc
  common/continuous_log.cc common/lattice_driver.cc common/lattice_learning.cc
  common/lattice_options.cc common/policy_file.cc common/q_network_file.cc common/replay_ring.cc
  env/lattice_features.cc env/lattice_mdp.cc env/potential_field.cc
  tabular/q_learning.cc tabular/q_table.cc)
add_library(planbench::learners ALIAS planbench_learners)
target_link_libraries(planbench_learners PUBLIC planbench::maps)
# Small Eigen networks (nn/) and the DQN family (dqn/).
target_sources(planbench_learners PRIVATE nn/mlp.cc nn/loss.cc nn/optimizer.cc)
target_sources(planbench_learners PRIVATE
  dqn/dqn_agent.cc dqn/dqn_method.cc
  dqn/replay_buffer.cc)
# The continuous differential-drive environment and DDPG / TD3 (env/drive_env, ddpg/).
target_sources(planbench_learners PRIVATE env/distance_field.cc env/drive_env.cc
  ddpg/ddpg_agent.cc ddpg/ddpg_file.cc ddpg/ddpg_method.cc)
# hrl-ddpg's hop controller, embedded at build time (BuiltinHopController), as the scenes are.
set(PLANBENCH_HOP_CONTROLLER ${PLANBENCH_INCLUDE_ROOT}/experiments/controllers/hrl-ddpg.controller)
set(PLANBENCH_EMBEDDED_CONTROLLER ${CMAKE_CURRENT_BINARY_DIR}/embedded_hop_controller.cc)
set(PLANBENCH_CONTROLLER_DEPENDS ${PLANBENCH_INCLUDE_ROOT}/cmake/embed_controller.cmake)
if(EXISTS ${PLANBENCH_HOP_CONTROLLER})
  list(APPEND PLANBENCH_CONTROLLER_DEPENDS ${PLANBENCH_HOP_CONTROLLER})
endif()
add_custom_command(OUTPUT ${PLANBENCH_EMBEDDED_CONTROLLER}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PLANBENCH_EMBEDDED_CONTROLLER}
    -DCONTROLLER=${PLANBENCH_HOP_CONTROLLER} -P ${PLANBENCH_INCLUDE_ROOT}/cmake/embed_controller.cmake
  DEPENDS ${PLANBENCH_CONTROLLER_DEPENDS}
  COMMENT "Embedding hrl-ddpg's hop controller" VERBATIM)
target_sources(planbench_learners PRIVATE ${PLANBENCH_EMBEDDED_CONTROLLER})
# a3c: the asynchronous actor-critic on real threads.
find_package(Threads REQUIRED)
target_sources(planbench_learners PRIVATE a3c/a3c_agent.cc a3c/a3c_method.cc a3c/shared_network.cc)
target_link_libraries(planbench_learners PUBLIC Threads::Threads)
# hrl-ddpg: the SMDP high level, its waypoint controllers, its table file (hrl/).
target_sources(planbench_learners PRIVATE hrl/high_level.cc hrl/hrl_method.cc hrl/option_table.cc
  hrl/scripted_controller.cc hrl/hop_controller.cc)
