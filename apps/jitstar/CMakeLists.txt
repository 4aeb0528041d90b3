file(GLOB JITSTAR_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(jitstar_cli ${JITSTAR_CLI_SOURCES})
set_target_properties(jitstar_cli PROPERTIES OUTPUT_NAME jitstar RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(jitstar_cli PRIVATE jitstar)
target_compile_options(jitstar_cli PRIVATE ${JITSTAR_WARNINGS})
# CLI11 is header-only and heavy: parse it (with OMPL and JSON) once for all commands.
if(JITSTAR_PRECOMPILED_HEADERS)
  target_precompile_headers(jitstar_cli PRIVATE
    <string> <vector> <CLI/CLI.hpp> <nlohmann/json.hpp>
    <ompl/base/SpaceInformation.h> <ompl/base/ProblemDefinition.h>)
endif()
# urdfdom reports through console_bridge: the CLI routes its messages (Messages.h).
find_package(console_bridge QUIET)
if(console_bridge_FOUND)
  target_link_libraries(jitstar_cli PRIVATE ${console_bridge_LIBRARIES})
  target_include_directories(jitstar_cli SYSTEM PRIVATE ${console_bridge_INCLUDE_DIRS})
  target_compile_definitions(jitstar_cli PRIVATE JITSTAR_HAVE_CONSOLE_BRIDGE)
endif()
