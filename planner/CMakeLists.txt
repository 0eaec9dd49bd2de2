pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# NLopt 2.7 (libnlopt-dev) for SLSQP, the dense SQP backend of small problems.
find_package(NLopt REQUIRED)
# results: the flight logs (FlightResult) are the result files' row types.
vleader_module(NAME planner DEPS vleader::scene vleader::results PRIVATE_DEPS PkgConfig::IPOPT NLopt::nlopt)
# OMPL (1.5) gives variables, not a target; private to the one file that finds initial paths.
find_package(ompl REQUIRED)
target_include_directories(vleader_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
# OMPL_LIBRARIES also names Boost's development symlinks (libboost_filesystem.so ...), which
# need not be installed: libompl.so already records its Boost runtime libraries, so link only
# the entries that exist.
set(_ompl_libs "")
foreach(_l ${OMPL_LIBRARIES})
  if(EXISTS "${_l}")
    list(APPEND _ompl_libs "${_l}")
  endif()
endforeach()
target_link_libraries(vleader_planner PRIVATE ${_ompl_libs})
