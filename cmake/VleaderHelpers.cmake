# Warnings for project code only; third-party headers come in as SYSTEM includes.
function(vleader_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter)
endfunction()

# vleader_module(NAME name [DEPS ...] [PRIVATE_DEPS ...])
# One static library per module: sources src/*.cpp, public headers include/.
function(vleader_module)
  cmake_parse_arguments(M "" "NAME" "DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB _src CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  if(NOT _src)
    # A module whose sources are not written yet still configures.
    set(_src ${CMAKE_CURRENT_BINARY_DIR}/empty_module.cpp)
    file(WRITE ${_src} "// no sources yet\n")
  endif()
  add_library(vleader_${M_NAME} STATIC ${_src})
  add_library(vleader::${M_NAME} ALIAS vleader_${M_NAME})
  # Installed as vleader::${M_NAME} too (vleaderConfig.cmake), its headers under include/vleader/.
  set_target_properties(vleader_${M_NAME} PROPERTIES EXPORT_NAME ${M_NAME} OUTPUT_NAME vleader_${M_NAME})
  target_include_directories(vleader_${M_NAME}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(vleader_${M_NAME} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  set_target_properties(vleader_${M_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  vleader_warnings(vleader_${M_NAME})
  install(TARGETS vleader_${M_NAME} EXPORT vleaderTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
