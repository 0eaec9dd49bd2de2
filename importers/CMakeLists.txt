find_package(assimp REQUIRED)
find_package(CGAL 5.5 REQUIRED)
vleader_module(NAME importers DEPS vleader::scene PRIVATE_DEPS assimp::assimp CGAL::CGAL)
