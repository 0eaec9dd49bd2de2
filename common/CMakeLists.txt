vleader_module(NAME common DEPS Eigen3::Eigen)
# The version is compiled into one file (vleaderVersion()), so no consumer of the installed
# headers sees a build-time macro.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/version.cpp PROPERTIES
  COMPILE_DEFINITIONS VLEADER_VERSION="${PROJECT_VERSION}")
