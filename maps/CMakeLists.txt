# The paper's scenes P1-P3 are compiled in from ../shared/scenes (regenerated when a scene file
# changes), so that a moved checkout or an installed binary still knows them.
set(PLANBENCH_SCENE_FILES ${PLANBENCH_SHARED_DIR}/scenes/P1.yaml
  ${PLANBENCH_SHARED_DIR}/scenes/P2.yaml ${PLANBENCH_SHARED_DIR}/scenes/P3.yaml)
foreach(scene IN LISTS PLANBENCH_SCENE_FILES)
  if(NOT EXISTS ${scene})
    message(FATAL_ERROR "planbench needs the paper's scenes in ${PLANBENCH_SHARED_DIR}/scenes "
      "(shared/ beside the checkout; see README): ${scene} is missing")
  endif()
endforeach()
# The dynamic scenes D1-D3 (P1-P3 with movers) and crossing live in this checkout's
# experiments/scenes and are compiled in the same way.
set(PLANBENCH_DYNAMIC_SCENE_FILES ${PLANBENCH_INCLUDE_ROOT}/experiments/scenes/D1.yaml
  ${PLANBENCH_INCLUDE_ROOT}/experiments/scenes/D2.yaml
  ${PLANBENCH_INCLUDE_ROOT}/experiments/scenes/D3.yaml
  ${PLANBENCH_INCLUDE_ROOT}/experiments/scenes/crossing.yaml)
set(PLANBENCH_EMBEDDED_SCENES ${CMAKE_CURRENT_BINARY_DIR}/embedded_scenes.cc)
string(REPLACE ";" "|" PLANBENCH_SCENE_LIST
  "${PLANBENCH_SCENE_FILES};${PLANBENCH_DYNAMIC_SCENE_FILES}")
add_custom_command(OUTPUT ${PLANBENCH_EMBEDDED_SCENES}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PLANBENCH_EMBEDDED_SCENES}
    -DSCENES=${PLANBENCH_SCENE_LIST} -P ${PLANBENCH_INCLUDE_ROOT}/cmake/embed_scenes.cmake
  DEPENDS ${PLANBENCH_SCENE_FILES} ${PLANBENCH_DYNAMIC_SCENE_FILES}
    ${PLANBENCH_INCLUDE_ROOT}/cmake/embed_scenes.cmake
  COMMENT "Embedding the built-in scenes P1-P3, D1-D3 and crossing" VERBATIM)

add_library(planbench_maps generator.cc grid.cc input.cc lattice.cc movingai.cc ros_map.cc scene.cc
  ${PLANBENCH_EMBEDDED_SCENES})
add_library(planbench::maps ALIAS planbench_maps)
target_link_libraries(planbench_maps PUBLIC planbench::method PRIVATE yaml-cpp)
install(FILES ${PLANBENCH_SCENE_FILES} ${PLANBENCH_DYNAMIC_SCENE_FILES}
  DESTINATION share/planbench/scenes)
