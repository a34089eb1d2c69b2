# `cmake --install build --prefix P`: what a host needs to embed psplat's renderer, found by
# find_package(psplat CONFIG REQUIRED) and linked as psplat::engine (docs/embedding.md).
#   P/include/psplat/{engine,core,scenes}/...   the headers, with the include paths they use
#   P/lib/libpsplat_{engine,core,scenes}.a       the libraries; the SPIR-V is compiled into engine
#   P/lib/cmake/psplat/                         psplatConfig.cmake, its version and targets
# The application layer (headless targets, image files, bench, fly-through) and the psplat
# program are not part of the package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PSPLAT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/psplat)
set(PSPLAT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/psplat)

set_target_properties(psplat_core PROPERTIES EXPORT_NAME core)
set_target_properties(psplat_scenes PROPERTIES EXPORT_NAME scenes)
install(TARGETS psplat_engine psplat_core psplat_scenes
  EXPORT psplatTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR})

install(FILES
  ${PROJECT_SOURCE_DIR}/engine/vk_check.h
  ${PROJECT_SOURCE_DIR}/engine/vk_object.h
  ${PROJECT_SOURCE_DIR}/engine/context.h
  ${PROJECT_SOURCE_DIR}/engine/resources.h
  ${PROJECT_SOURCE_DIR}/engine/host_view.h
  ${PROJECT_SOURCE_DIR}/engine/splat_renderer.h
  ${PROJECT_SOURCE_DIR}/engine/compute_renderer.h
  DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/engine)
# core/splat_math.glsl is C++ too (core/splat_math.h includes it), and core/splat_shared.h is
# the layout both sides read.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/core
  FILES_MATCHING PATTERN "*.h" PATTERN "*.glsl")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/scenes
  FILES_MATCHING PATTERN "*.h" PATTERN "bench" EXCLUDE PATTERN "images" EXCLUDE)

install(EXPORT psplatTargets NAMESPACE psplat:: DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/psplatConfig.cmake.in
  ${PROJECT_BINARY_DIR}/psplatConfig.cmake
  INSTALL_DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/psplatConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/psplatConfig.cmake ${PROJECT_BINARY_DIR}/psplatConfigVersion.cmake
  DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
