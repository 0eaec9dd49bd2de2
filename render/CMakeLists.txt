pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
vleader_module(NAME render DEPS vleader::scene vleader::planner
  PRIVATE_DEPS PkgConfig::OSMESA Freetype::Freetype PNG::PNG)
