# The scene model every other part shares: the camera, image, kernel, splats and ellipsoidal
# shapes, their names and validation, and psplat::Error. It depends on GLM alone.
add_library(psplat_model STATIC
  scene.cpp
  ellipsoid.cpp
  view_colour.cpp
  layer_names.cpp
)
# The source root (psplat's internal headers) in the build tree; the public headers
# (include/psplat/) in both trees: once installed, the prefix's include/ alone (cmake/install.cmake).
target_include_directories(psplat_model PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>)
target_link_libraries(psplat_model PUBLIC glm::glm)
set_target_properties(psplat_model PROPERTIES EXPORT_NAME model)
add_library(psplat::model ALIAS psplat_model)
