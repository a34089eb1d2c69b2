# `cmake --install build --prefix P`: what a host needs to embed psplat's renderer, found by
# find_package(psplat 0.2 CONFIG REQUIRED) and linked as psplat::engine (docs/embedding.md).
#   P/include/psplat/psplat.h, scene.h, settings.h   the public API, and nothing of psplat's
#                                                    internals (engine/, core/, model/, scenes/)
#   P/include/psplat/loaders.h                       the loaders' facade (component loaders)
#   P/include/psplat/third_party/vk_mem_alloc.h      the VMA release psplat was built with, for
#                                                    hosts that own a VmaAllocator
#   P/lib/libpsplat_{engine,core,model}.a            the libraries (the engine's archive needs
#                                                    the other two); the SPIR-V is compiled in
#   P/lib/libpsplat_loaders.a                        the data loaders (component loaders)
#   P/lib/cmake/psplat/                              psplatConfig.cmake, its version and targets
#   P/share/doc/psplat/third_party/vma/LICENSE.txt   VMA's licence
# Every exported target's include directory in the install tree is P/include alone. The engine
# component needs Vulkan's headers, GLM and Threads only; the optional component `loaders`
# (find_package(psplat COMPONENTS loaders)) brings ZLIB and TinyGLTF, which its archive links.
# The application (app/: headless targets, image files, bench, fly-through, the psplat program)
# is not part of the package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PSPLAT_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/psplat)
set(PSPLAT_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/psplat)

install(TARGETS psplat_engine psplat_core psplat_model
  EXPORT psplatTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES
  ${PROJECT_SOURCE_DIR}/include/psplat/psplat.h
  ${PROJECT_SOURCE_DIR}/include/psplat/scene.h
  ${PROJECT_SOURCE_DIR}/include/psplat/settings.h
  DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/third_party/vma/vk_mem_alloc.h
  DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR}/third_party)
install(FILES ${PROJECT_SOURCE_DIR}/third_party/vma/LICENSE.txt
  DESTINATION ${CMAKE_INSTALL_DOCDIR}/third_party/vma)

# The loaders component where the loaders are built (PSPLAT_BUILD_LOADERS, or what needs them);
# without it the config refuses the component, saying so.
if(TARGET psplat_loaders)
  install(TARGETS psplat_loaders
    EXPORT psplatLoadersTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(FILES ${PROJECT_SOURCE_DIR}/include/psplat/loaders.h DESTINATION ${PSPLAT_INSTALL_INCLUDEDIR})
  install(EXPORT psplatLoadersTargets NAMESPACE psplat:: DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
endif()

install(EXPORT psplatTargets NAMESPACE psplat:: DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/psplatConfig.cmake.in
  ${PROJECT_BINARY_DIR}/psplatConfig.cmake
  INSTALL_DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
# 0.x: a minor version changes the API (0.2 replaced the engine's internal headers with
# psplat/psplat.h), so only the same minor version is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/psplatConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/psplatConfig.cmake ${PROJECT_BINARY_DIR}/psplatConfigVersion.cmake
  DESTINATION ${PSPLAT_INSTALL_CMAKEDIR})
