# Install rules and the CMake package: another project says find_package(fuzzygait) and links
#   fuzzygait::fuzzygait  (libfuzzygait.so, the C API of include/fuzzygait/fuzzygait.h)
#   fuzzygait::capi, fuzzygait::gait, fuzzygait::motion, fuzzygait::world, fuzzygait::body, fuzzygait::fuzzy
#   (static, C++)
# Components: fuzzygait_sdk (libraries, headers, package files) and fuzzygait_cli (the command line).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(FUZZYGAIT_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/fuzzygait")
# The runtime layers (motion for the 3D body's skeleton, which gait poses); the tools' layers (learn,
# render) need more packages and stay in the tree.
set(fuzzygait_installed_layers fuzzy body world motion gait)
set(fuzzygait_installed_targets fuzzygait_capi fuzzygait_shared)
foreach(layer IN LISTS fuzzygait_installed_layers)
  if(TARGET fuzzygait_${layer})
    list(APPEND fuzzygait_installed_targets fuzzygait_${layer})
    set_target_properties(fuzzygait_${layer} PROPERTIES EXPORT_NAME ${layer})
  endif()
endforeach()
set_target_properties(fuzzygait_capi PROPERTIES EXPORT_NAME capi)
set_target_properties(fuzzygait_shared PROPERTIES EXPORT_NAME fuzzygait)

install(TARGETS ${fuzzygait_installed_targets} EXPORT fuzzygaitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fuzzygait_sdk
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT fuzzygait_sdk
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT fuzzygait_sdk
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/fuzzygait" DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT fuzzygait_sdk)
if(TARGET fuzzygait)
  install(TARGETS fuzzygait RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT fuzzygait_cli)
endif()
install(EXPORT fuzzygaitTargets NAMESPACE fuzzygait:: DESTINATION ${FUZZYGAIT_INSTALL_CMAKEDIR} COMPONENT fuzzygait_sdk)

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/fuzzygaitConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/fuzzygaitConfig.cmake" INSTALL_DESTINATION ${FUZZYGAIT_INSTALL_CMAKEDIR})
write_basic_package_version_file("${PROJECT_BINARY_DIR}/fuzzygaitConfigVersion.cmake"
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES "${PROJECT_BINARY_DIR}/fuzzygaitConfig.cmake" "${PROJECT_BINARY_DIR}/fuzzygaitConfigVersion.cmake"
  DESTINATION ${FUZZYGAIT_INSTALL_CMAKEDIR} COMPONENT fuzzygait_sdk)
