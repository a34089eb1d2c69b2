# `cmake --install build --prefix P`: what a host needs to embed psplat's renderer, found by
# find_package(psplat CONFIG REQUIRED) and linked as psplat::engine (docs/embedding.md).
#   P/include/psplat/{engine,core,model}/...   the engine's headers and the ones they include
#   P/include/psplat/scenes/...                the loaders' headers (component loaders)
#   P/lib/libpsplat_{engine,core,model}.a      the libraries; the SPIR-V is compiled into engine
#   P/lib/libpsplat_loaders.a                  the data loaders (component loaders)
#   P/lib/cmake/psplat/                        psplatConfig.cmake, its version and targets
# The engine component needs Vulkan, GLM and Threads only; the optional component `loaders`
# (find_package(psplat COMPONENTS loaders)) brings nlohmann_json, ZLIB and TinyGLTF with it. The
# application (app/: headless targets, image files, bench, fly-through, the psplat program) is
# not part of the package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PSPLAT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/psplat)
set(PSPLAT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/psplat)

install(TARGETS psplat_engine psplat_core psplat_model
  EXPORT psplatTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR})
# The loaders component where the loaders are built (PSPLAT_BUILD_LOADERS, or what needs them);
# without it the config refuses the component, saying so.
if(TARGET psplat_loaders)
  install(TARGETS psplat_loaders
    EXPORT psplatLoadersTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR})
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenes/ DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/scenes
    FILES_MATCHING PATTERN "*.h" PATTERN "images" EXCLUDE)
  install(EXPORT psplatLoadersTargets NAMESPACE psplat:: DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
endif()

install(FILES
  ${PROJECT_SOURCE_DIR}/engine/vk_check.h
  ${PROJECT_SOURCE_DIR}/engine/vk_object.h
  ${PROJECT_SOURCE_DIR}/engine/context.h
  ${PROJECT_SOURCE_DIR}/engine/resources.h
  ${PROJECT_SOURCE_DIR}/engine/commands.h
  ${PROJECT_SOURCE_DIR}/engine/readback.h
  ${PROJECT_SOURCE_DIR}/engine/host_view.h
  ${PROJECT_SOURCE_DIR}/engine/device_workarounds.h
  ${PROJECT_SOURCE_DIR}/engine/splat_renderer.h
  ${PROJECT_SOURCE_DIR}/engine/compute_renderer.h
  DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/engine)
# core/splat_math.glsl is C++ too (core/splat_math.h includes it), and core/splat_shared.h is
# the layout both sides read.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core/ DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/core
  FILES_MATCHING PATTERN "*.h" PATTERN "*.glsl")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/model/ DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/model
  FILES_MATCHING PATTERN "*.h")

install(EXPORT psplatTargets NAMESPACE psplat:: DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/psplatConfig.cmake.in
  ${PROJECT_BINARY_DIR}/psplatConfig.cmake
  INSTALL_DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/psplatConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/psplatConfig.cmake ${PROJECT_BINARY_DIR}/psplatConfigVersion.cmake
  DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
