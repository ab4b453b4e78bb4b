# The Python package `fingergait` (python/fingergait/, pybind11): the extension module
# fingergait._fingergait built from src/, and the package's Python files beside it in
# ${PROJECT_BINARY_DIR}/python/fingergait, so that PYTHONPATH=${PROJECT_BINARY_DIR}/python
# imports the build tree's package (the pytest suite of tests/python does). Installed into
# the Python site directory under CMAKE_INSTALL_PREFIX (FINGERGAIT_PYTHON_INSTALL_DIR).

# The module's own sources, split by concern.
set(FINGERGAIT_PYTHON_SOURCES
  src/module.cpp src/errors.cpp src/interrupt.cpp src/shape.cpp src/rows.cpp src/fc.cpp
  src/fc_batch.cpp src/mu_critical.cpp src/atlas.cpp src/run.cpp src/plan.cpp src/render.cpp
  src/export.cpp src/view.cpp)
set(FINGERGAIT_PYTHON_FILES
  fingergait/__init__.py fingergait/__init__.pyi fingergait/errors.py fingergait/py.typed
  fingergait/sweep.py fingergait/_batch.py fingergait/_common.py fingergait/_scenario.py
  fingergait/_run.py fingergait/_plan.py
  fingergait/_sweep/__init__.py fingergait/_sweep/spec.py fingergait/_sweep/paths.py
  fingergait/_sweep/yaml_io.py fingergait/_sweep/point.py
  fingergait/_sweep/schedule.py fingergait/_sweep/cluster.py fingergait/_sweep/store.py
  fingergait/_sweep/results.py fingergait/_sweep/figure.py fingergait/_sweep/interrupt.py
  fingergait/_sweep/runner.py fingergait/_sweep/command.py)

pybind11_add_module(fingergait_python MODULE NO_EXTRAS ${FINGERGAIT_PYTHON_SOURCES})
set_target_properties(fingergait_python PROPERTIES
  OUTPUT_NAME _fingergait
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/fingergait
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(fingergait_python PRIVATE
  fingergait::core fingergait::sim fingergait::record fingergait::plan fingergait::render
  fingergait::figures fingergait::mjcf)
fingergait_target_defaults(fingergait_python)

# The package's Python files, copied beside the module at build time.
set(copied)
foreach(file ${FINGERGAIT_PYTHON_FILES})
  set(out ${PROJECT_BINARY_DIR}/python/${file})
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${file} ${out}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${file} VERBATIM)
  list(APPEND copied ${out})
endforeach()
add_custom_target(fingergait_python_files ALL DEPENDS ${copied})
add_dependencies(fingergait_python fingergait_python_files)

# The site directory under the prefix: lib/python3.X/dist-packages on Debian (where
# /usr/local/lib/python3.X/dist-packages is on the system interpreter's path), else
# lib/python3.X/site-packages.
if(Python3_SITEARCH MATCHES "dist-packages$")
  set(site dist-packages)
else()
  set(site site-packages)
endif()
set(FINGERGAIT_PYTHON_INSTALL_DIR
  "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/${site}"
  CACHE STRING "Where the package fingergait is installed, relative to CMAKE_INSTALL_PREFIX")
install(TARGETS fingergait_python LIBRARY DESTINATION ${FINGERGAIT_PYTHON_INSTALL_DIR}/fingergait
        COMPONENT python)
foreach(file ${FINGERGAIT_PYTHON_FILES})
  get_filename_component(package ${file} DIRECTORY)
  install(FILES ${file} DESTINATION ${FINGERGAIT_PYTHON_INSTALL_DIR}/${package} COMPONENT python)
endforeach()
