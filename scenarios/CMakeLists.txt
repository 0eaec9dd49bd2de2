find_package(yaml-cpp 0.7 REQUIRED)
vleader_module(NAME scenarios DEPS vleader::scene vleader::results vleader::planner PRIVATE_DEPS yaml-cpp)
