find_package(assimp REQUIRED)
find_package(CGAL 5.5 REQUIRED)
# libsdformat 12 (libsdformat-dev) reads Gazebo worlds; private to world_import.cpp.
find_package(sdformat12 REQUIRED)
vleader_module(NAME importers DEPS vleader::scene PRIVATE_DEPS assimp::assimp CGAL::CGAL sdformat12::sdformat12)
