# psplat taken by a separate host project, the three ways docs/embedding.md gives, each a test
# labelled `install` that configures, builds and runs the host in a folder of its own.

# The installed package (examples/host, examples/engine_only, examples/loaders), the host
# example's frame checked by psplat_check_host_frame: psplat's PNG reader and GoogleTest.
if(PSPLAT_INSTALL)
  find_package(PNG REQUIRED)
  find_package(GTest REQUIRED)
  add_executable(psplat_check_host_frame check_frame.cpp)
  target_link_libraries(psplat_check_host_frame PRIVATE psplat_app GTest::gtest)
  # It reads the frame with the tests' shared reader, included as "tests/common/png_image.h".
  target_include_directories(psplat_check_host_frame PRIVATE ${PROJECT_SOURCE_DIR})
  add_test(NAME install.HostExampleFindsThePackageAndHidesSplatsBehindItsMesh
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_host_example.sh ${PROJECT_BINARY_DIR}
            $<TARGET_FILE:psplat_check_host_frame>)
  set_tests_properties(install.HostExampleFindsThePackageAndHidesSplatsBehindItsMesh PROPERTIES
    LABELS "install;device" ENVIRONMENT "PSPLAT_DEVICE=${PSPLAT_TEST_DEVICE}")
endif()

# psplat's source tree as a sub-project: tests/install/add_subdirectory and
# tests/install/fetch_content, both on examples/engine_only/main.cpp, which checks its frame.
# Each builds in a fixed folder under this one (emptied before and after), so that the
# compiler launcher psplat was configured with (ccache) finds the last run's objects.
set(psplat_subproject_environment "PSPLAT_DEVICE=${PSPLAT_TEST_DEVICE}")
if(CMAKE_CXX_COMPILER_LAUNCHER)
  list(APPEND psplat_subproject_environment "CMAKE_CXX_COMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}")
endif()
add_test(NAME install.AddSubdirectoryBuildsTheEngineAloneAndDrawsASplat
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_subproject.sh add_subdirectory ${CMAKE_CURRENT_BINARY_DIR}/add_subdirectory)
add_test(NAME install.FetchContentBuildsTheEngineAndLoadersAndDrawsASplat
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_subproject.sh fetch_content ${CMAKE_CURRENT_BINARY_DIR}/fetch_content)
set_tests_properties(install.AddSubdirectoryBuildsTheEngineAloneAndDrawsASplat
  install.FetchContentBuildsTheEngineAndLoadersAndDrawsASplat PROPERTIES
  LABELS "install;device" ENVIRONMENT "${psplat_subproject_environment}")
