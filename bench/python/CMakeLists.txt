# The pybind11 extension planbench._core and the pure-Python package around it (planbench/),
# assembled in ${PLANBENCH_PYTHON_DIR}/planbench so that the build tree imports it
# (PYTHONPATH=build/python), and installed where /usr/bin/python3 finds it.
pybind11_add_module(planbench_python MODULE NO_EXTRAS core_module.cc scene_bindings.cc method_bindings.cc
  env_bindings.cc vec_env_bindings.cc evaluate_bindings.cc policy_method.cc
  lattice_policy_method.cc)
target_link_libraries(planbench_python PRIVATE planbench::bench)
set_target_properties(planbench_python PROPERTIES OUTPUT_NAME _core
  LIBRARY_OUTPUT_DIRECTORY ${PLANBENCH_PYTHON_DIR}/planbench)
target_compile_definitions(planbench_python PRIVATE PLANBENCH_VERSION="${PROJECT_VERSION}")
# Every library the module links is compiled as position-independent code.
foreach(lib planbench_geometry planbench_method planbench_maps planbench_planners
            planbench_learners planbench_results planbench_bench)
  if(TARGET ${lib})
    set_target_properties(${lib} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

file(GLOB PLANBENCH_PY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/planbench/*.py)
set(copied)
foreach(src ${PLANBENCH_PY_SOURCES})
  get_filename_component(name ${src} NAME)
  set(dst ${PLANBENCH_PYTHON_DIR}/planbench/${name})
  add_custom_command(OUTPUT ${dst} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${src} ${dst}
    DEPENDS ${src} COMMENT "planbench: copying ${name}")
  list(APPEND copied ${dst})
endforeach()
add_custom_target(planbench_python_package ALL DEPENDS ${copied})
add_dependencies(planbench_python planbench_python_package)

# `cmake --install build` (default prefix /usr/local): /usr/local/lib/python3/dist-packages is
# not on Debian's path, lib/python3.X/dist-packages is; a --prefix elsewhere needs PYTHONPATH.
set(PLANBENCH_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "where `cmake --install` puts the planbench package, under the prefix")
install(TARGETS planbench_python LIBRARY DESTINATION ${PLANBENCH_PYTHON_INSTALL_DIR}/planbench)
install(FILES ${PLANBENCH_PY_SOURCES} DESTINATION ${PLANBENCH_PYTHON_INSTALL_DIR}/planbench)
