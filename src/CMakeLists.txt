file(GLOB_RECURSE JITSTAR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(jitstar ${JITSTAR_SOURCES})
target_include_directories(jitstar
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/planner)
target_include_directories(jitstar SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS} ${TINYXML_INCLUDE_DIR})
target_link_libraries(jitstar PUBLIC ompl_external Eigen3::Eigen nlohmann_json::nlohmann_json
                              PRIVATE Boost::boost ${urdfdom_LIBRARIES} ${TINYXML_LIBRARY}
                                      yaml-cpp)
target_compile_definitions(jitstar PRIVATE
  JITSTAR_SHARED_DATA_DIR="${JITSTAR_SHARED_DATA_DIR}")
target_compile_options(jitstar PRIVATE ${JITSTAR_WARNINGS})
