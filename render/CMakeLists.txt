pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
# OSMesa exports the GL entry points itself: never add OpenGL::GL here (docs/dependencies.md).
# render reads result files (through results) only; it needs the scene types, not the planner.
vleader_module(NAME render DEPS vleader::scene vleader::results
  PRIVATE_DEPS PkgConfig::OSMESA Freetype::Freetype PNG::PNG)
