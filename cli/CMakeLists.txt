find_package(CLI11 CONFIG REQUIRED)
file(GLOB _cli_src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(vleader ${_cli_src})
target_include_directories(vleader PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vleader PRIVATE vleader::common vleader::scene vleader::results vleader::planner vleader::scenarios
  vleader::render vleader::importers CLI11::CLI11)
vleader_warnings(vleader)
# Where the program finds the shipped scenarios: share/vleader beside an installed binary
# (relative to it), else the source tree of a build tree's binary.
target_compile_definitions(vleader PRIVATE VLEADER_SOURCE_DIR="${VLEADER_SOURCE_DIR}"
  VLEADER_DATA_FROM_BIN="${VLEADER_DATA_FROM_BIN}")
