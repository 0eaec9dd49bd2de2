pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# cairo draws the PDF figures (vector output; its types stay in render/src).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo cairo-pdf cairo-ft)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
# OSMesa exports the GL entry points itself: never add OpenGL::GL here (docs/dependencies.md).
# render reads result files (through results) only; it needs the scene types, not the planner.
vleader_module(NAME render DEPS vleader::scene vleader::results
  PRIVATE_DEPS PkgConfig::OSMESA PkgConfig::CAIRO Freetype::Freetype PNG::PNG)
