vleader_module(NAME common DEPS Eigen3::Eigen)
target_compile_definitions(vleader_common PUBLIC VLEADER_VERSION="${PROJECT_VERSION}"
  VLEADER_SOURCE_DIR="${VLEADER_SOURCE_DIR}")
