# install(): the libraries, public headers, the CLI, the figure script, the data, and the
# CMake package (jitstarConfig.cmake, jitstarConfigVersion.cmake, jitstarTargets.cmake)
# exporting jitstar::jitstar and jitstar::core, ::planners, ::robot, ::bench, ::view.
include(CMakePackageConfigHelpers)

foreach(lib core planners robot bench view)
  set_target_properties(jitstar_${lib} PROPERTIES EXPORT_NAME ${lib})
endforeach()
install(TARGETS jitstar jitstar_core jitstar_planners jitstar_robot jitstar_bench jitstar_view
        EXPORT jitstarTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS jitstar_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/jitstar
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

set(JITSTAR_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/jitstar)
install(EXPORT jitstarTargets NAMESPACE jitstar:: DESTINATION ${JITSTAR_CMAKE_DIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/jitstarConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/jitstarConfig.cmake
                              INSTALL_DESTINATION ${JITSTAR_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/jitstarConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/jitstarConfig.cmake
              ${PROJECT_BINARY_DIR}/jitstarConfigVersion.cmake
        DESTINATION ${JITSTAR_CMAKE_DIR})

# PREFIX/share/jitstar: what the installed CLI finds beside itself (jitstar/DataFiles.h).
set(JITSTAR_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/jitstar)
install(PROGRAMS ${PROJECT_SOURCE_DIR}/scripts/plot_benchmark.py DESTINATION ${JITSTAR_SHARE_DIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/data/ DESTINATION ${JITSTAR_SHARE_DIR}/data)
# three.js for the 3-D views (web/node_modules after `npm ci`; its MIT licence with it).
set(JITSTAR_THREE_DIR ${PROJECT_SOURCE_DIR}/web/node_modules/three)
install(FILES ${JITSTAR_THREE_DIR}/build/three.module.min.js
        DESTINATION ${JITSTAR_SHARE_DIR}/web/node_modules/three/build OPTIONAL)
install(FILES ${JITSTAR_THREE_DIR}/LICENSE
        DESTINATION ${JITSTAR_SHARE_DIR}/web/node_modules/three OPTIONAL)
# The presets' robots (spherized URDF and SRDF, about 170 kB, Apache-2.0) from the shared
# data, so that `jitstar plan --robot panda` works from an installed tree; the
# MotionBenchMaker problems stay outside (JITSTAR_DATA_DIR).
set(JITSTAR_PRESET_FILES panda/panda_spherized.urdf panda/panda.srdf
                         baxter/baxter_spherized.urdf baxter/baxter.srdf)
set(JITSTAR_PRESETS_FOUND TRUE)
foreach(file IN LISTS JITSTAR_PRESET_FILES)
  if(EXISTS ${JITSTAR_SHARED_DATA_DIR}/robots/${file})
    get_filename_component(folder ${file} DIRECTORY)
    install(FILES ${JITSTAR_SHARED_DATA_DIR}/robots/${file}
            DESTINATION ${JITSTAR_SHARE_DIR}/data/robots/${folder})
  else()
    set(JITSTAR_PRESETS_FOUND FALSE)
  endif()
endforeach()
if(EXISTS ${JITSTAR_SHARED_DATA_DIR}/licenses/VAMP-Apache-2.0.txt)
  install(FILES ${JITSTAR_SHARED_DATA_DIR}/licenses/VAMP-Apache-2.0.txt
          DESTINATION ${JITSTAR_SHARE_DIR}/data/robots)
endif()
if(NOT JITSTAR_PRESETS_FOUND)
  message(STATUS "Preset robots not in ${JITSTAR_SHARED_DATA_DIR}/robots: an installed "
                 "jitstar needs JITSTAR_DATA_DIR for --robot panda/baxter/two-pandas")
endif()
