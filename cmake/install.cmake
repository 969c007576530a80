# Install rules and CMake package files for badatp (included from the top CMakeLists when BADATP_INSTALL is ON).
#
# Consumers:
#   find_package(badatp 0.1 REQUIRED)           # installed prefix (CMAKE_PREFIX_PATH) or build tree (badatp_DIR)
#   target_link_libraries(app PRIVATE badatp::badatp)   # header-only core (C++17, no dependencies)
#   target_link_libraries(app PRIVATE badatp::arrays)   # + the batch and the fleet (Eigen 3.4)
#   target_link_libraries(app PRIVATE badatp::loader)   # compiled BADA file loader (static; needs fmt at link time)
#   target_link_libraries(app PRIVATE badatp::weather)  # + the GRIB weather reader (static; ecCodes)
# Components: `find_package(badatp 0.1 REQUIRED COMPONENTS loader arrays)` fails when the loader was
# not built or Eigen is not found.
include(CMakePackageConfigHelpers)

set(BADATP_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/badatp"
    CACHE STRING "Install directory (relative to the prefix) of badatp's CMake package files")
mark_as_advanced(BADATP_INSTALL_CMAKEDIR)

# Headers: the whole public tree include/badatp/**.
install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/badatp"
        DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
        COMPONENT badatp_Development
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")

set(_badatp_export_targets badatp)
if(TARGET badatp_arrays)
  list(APPEND _badatp_export_targets badatp_arrays)
endif()
if(TARGET badatp_route)
  list(APPEND _badatp_export_targets badatp_route)
endif()
if(TARGET badatp_loader)
  list(APPEND _badatp_export_targets badatp_loader)
endif()
if(TARGET badatp_weather)
  list(APPEND _badatp_export_targets badatp_weather)
endif()
set_target_properties(badatp PROPERTIES EXPORT_NAME badatp)

install(TARGETS ${_badatp_export_targets}
        EXPORT badatpTargets
        ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT badatp_Development
        LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}" COMPONENT badatp_Runtime
        RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}" COMPONENT badatp_Runtime
        INCLUDES DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")

install(EXPORT badatpTargets
        NAMESPACE badatp::
        FILE badatpTargets.cmake
        DESTINATION "${BADATP_INSTALL_CMAKEDIR}"
        COMPONENT badatp_Development)

# (The command-line tools install themselves from tools/CMakeLists.txt; they are not exported.)

if(EXISTS "${PROJECT_SOURCE_DIR}/LICENSE")
  install(FILES "${PROJECT_SOURCE_DIR}/LICENSE" DESTINATION "${CMAKE_INSTALL_DOCDIR}" COMPONENT badatp_Runtime)
endif()

# Values substituted into badatpConfig.cmake.in.
if(TARGET badatp_loader)
  set(BADATP_CONFIG_HAS_LOADER ON)
else()
  set(BADATP_CONFIG_HAS_LOADER OFF)
endif()

# Installed config file.
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/badatpConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/cmake/install/badatpConfig.cmake"
  INSTALL_DESTINATION "${BADATP_INSTALL_CMAKEDIR}")

# Version file, shared by the install and the build tree. SameMinorVersion: 0.1.x satisfies
# find_package(badatp 0.1) but 0.2 does not (0.x minor releases may break the API).
if(TARGET badatp_loader)
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/badatpConfigVersion.cmake"
                                   VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion)
else()
  # Header-only install: usable whatever the consumer's pointer size.
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/badatpConfigVersion.cmake"
                                   VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
endif()

install(FILES "${PROJECT_BINARY_DIR}/cmake/install/badatpConfig.cmake"
              "${PROJECT_BINARY_DIR}/badatpConfigVersion.cmake"
        DESTINATION "${BADATP_INSTALL_CMAKEDIR}"
        COMPONENT badatp_Development)

# Build tree: -Dbadatp_DIR=<this build dir> works without installing.
export(EXPORT badatpTargets NAMESPACE badatp:: FILE "${PROJECT_BINARY_DIR}/badatpTargets.cmake")
configure_package_config_file(
  "${CMAKE_CURRENT_LIST_DIR}/badatpConfig.cmake.in"
  "${PROJECT_BINARY_DIR}/badatpConfig.cmake"
  INSTALL_DESTINATION "${PROJECT_BINARY_DIR}"
  INSTALL_PREFIX "${PROJECT_BINARY_DIR}")

unset(_badatp_export_targets)
