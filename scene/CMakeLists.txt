find_package(fcl 0.7 REQUIRED)
find_package(CGAL 5.5 REQUIRED)
vleader_module(NAME scene DEPS vleader::common PRIVATE_DEPS fcl CGAL::CGAL)
