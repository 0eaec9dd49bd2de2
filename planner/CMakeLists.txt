pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
vleader_module(NAME planner DEPS vleader::scene PRIVATE_DEPS PkgConfig::IPOPT)
