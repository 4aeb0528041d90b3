# The Python module `jitstar`: the extension jitstar._jitstar (pybind11) and the package
# python/jitstar, laid out in the build tree as build/python/jitstar (PYTHONPATH=build/python)
# and installed under PREFIX/lib/python3/dist-packages/jitstar.
pybind11_add_module(jitstar_python MODULE NO_EXTRAS src/module.cpp src/InMemory.cpp src/Trajectory.cpp)
set_target_properties(jitstar_python PROPERTIES
  OUTPUT_NAME _jitstar
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python/jitstar)
target_link_libraries(jitstar_python PRIVATE jitstar)
target_compile_options(jitstar_python PRIVATE ${JITSTAR_WARNINGS})
add_dependencies(jitstar_python jitstar_git_commit)

# The package's Python files beside the extension (copied at every build).
set(JITSTAR_PYTHON_FILES jitstar/__init__.py)
foreach(file IN LISTS JITSTAR_PYTHON_FILES)
  add_custom_command(TARGET jitstar_python POST_BUILD
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${file}
            ${PROJECT_BINARY_DIR}/python/${file}
    VERBATIM)
endforeach()

set(JITSTAR_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the Python package is installed, relative to the prefix")
install(TARGETS jitstar_python LIBRARY DESTINATION ${JITSTAR_PYTHON_INSTALL_DIR}/jitstar)
install(FILES ${JITSTAR_PYTHON_FILES} DESTINATION ${JITSTAR_PYTHON_INSTALL_DIR}/jitstar)

if(JITSTAR_BUILD_TESTS)
  # pytest on python/tests with the module from the build tree and the CLI to compare with.
  add_test(NAME python_tests
           COMMAND ${JITSTAR_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_tests PROPERTIES
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;JITSTAR_CLI=$<TARGET_FILE:jitstar_cli>;JITSTAR_SOURCE_DIR=${PROJECT_SOURCE_DIR};JITSTAR_SHARED_DATA_DIR=${JITSTAR_SHARED_DATA_DIR}")
endif()
