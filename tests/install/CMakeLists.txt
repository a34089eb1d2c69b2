# The host example's frame check (tests/install/check_host_example.sh runs it): psplat's PNG reader and
# GoogleTest.
find_package(PNG REQUIRED)
find_package(GTest REQUIRED)
add_executable(psplat_check_host_frame check_frame.cpp)
target_link_libraries(psplat_check_host_frame PRIVATE psplat_app GTest::gtest)
# It reads the frame with the tests' shared reader, included as "tests/common/png_image.h".
target_include_directories(psplat_check_host_frame PRIVATE ${PROJECT_SOURCE_DIR})
