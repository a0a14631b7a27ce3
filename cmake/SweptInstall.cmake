# Install rules and the CMake package (included by the top-level
# CMakeLists.txt when SWEPT_INSTALL is on):
#
#   include/swept/**            the public headers, with the generated version.h
#   lib/libswept_*.a            the libraries (shared with BUILD_SHARED_LIBS)
#   bin/swept                   the program
#   lib/cmake/swept/            sweptConfig.cmake, sweptConfigVersion.cmake and
#                               sweptTargets*.cmake: find_package(swept) gives swept::core,
#                               swept::io, swept::view, swept::render and swept::swept
#   lib/pkgconfig/swept.pc      pkg-config for swept_core + swept_io
#   share/doc/swept/LICENSE
#
# The build tree is a package too: -Dswept_DIR=<build> finds it there.

include(CMakePackageConfigHelpers)

set(SWEPT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/swept)
set(swept_installed_targets swept_core swept_io swept_view swept)
if(TARGET swept_render)
  list(APPEND swept_installed_targets swept_render)
endif()

install(TARGETS ${swept_installed_targets} EXPORT sweptTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/swept ${SWEPT_GENERATED_INCLUDE_DIR}/swept
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.h")
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})

# The package: targets, config and version, for the install tree and for the
# build tree.
install(EXPORT sweptTargets NAMESPACE swept:: DESTINATION ${SWEPT_CMAKE_DIR})
export(EXPORT sweptTargets NAMESPACE swept:: FILE ${PROJECT_BINARY_DIR}/sweptTargets.cmake)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/sweptConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/sweptConfig.cmake INSTALL_DESTINATION ${SWEPT_CMAKE_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/sweptConfig.cmake.in
  ${PROJECT_BINARY_DIR}/sweptConfig.cmake INSTALL_DESTINATION ${PROJECT_BINARY_DIR}
  INSTALL_PREFIX ${PROJECT_BINARY_DIR})
# While the major version is 0 a new minor version may break the API (as the
# SOVERSION says), so 0.1.x satisfies find_package(swept 0.1) and 0.2 does
# not; from 1.0 on, any later 1.x satisfies a request for 1.y.
if(PROJECT_VERSION_MAJOR EQUAL 0)
  set(swept_compatibility SameMinorVersion)
else()
  set(swept_compatibility SameMajorVersion)
endif()
write_basic_package_version_file(${PROJECT_BINARY_DIR}/sweptConfigVersion.cmake
  COMPATIBILITY ${swept_compatibility})
install(FILES ${PROJECT_BINARY_DIR}/package/sweptConfig.cmake ${PROJECT_BINARY_DIR}/sweptConfigVersion.cmake
  DESTINATION ${SWEPT_CMAKE_DIR})

# pkg-config: relocatable (paths relative to the .pc file's own folder), so
# that `cmake --install build --prefix DIR` gives a swept.pc that is right
# in DIR.
set(swept_pc_dir ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(SWEPT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(SWEPT_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(SWEPT_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH swept_pc_up "/prefix/${swept_pc_dir}" "/prefix")
  string(REGEX REPLACE "/$" "" swept_pc_up "${swept_pc_up}")
  set(SWEPT_PC_PREFIX "\${pcfiledir}/${swept_pc_up}")
  set(SWEPT_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(SWEPT_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(${CMAKE_CURRENT_LIST_DIR}/swept.pc.in ${PROJECT_BINARY_DIR}/package/swept.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/package/swept.pc DESTINATION ${swept_pc_dir})
