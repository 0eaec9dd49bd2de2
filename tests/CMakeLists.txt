find_package(GTest REQUIRED)
include(GoogleTest)
find_package(nlohmann_json 3 REQUIRED)

# One test executable per folder: tests/unit/<module>/*.cpp -> test_<module>.
# Adding a test file needs no CMake edit. `LABEL word` gives the folder's tests a ctest label.
function(vleader_test_folder dir name)
  cmake_parse_arguments(_opt "" "LABEL" "" ${ARGN})
  set(_libs ${_opt_UNPARSED_ARGUMENTS})
  file(GLOB _t CONFIGURE_DEPENDS ${dir}/*.cpp)
  if(NOT _t)
    return()
  endif()
  add_executable(${name} ${_t})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE ${_libs} GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${name} PRIVATE
    VLEADER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data"
    VLEADER_SCENARIOS_DIR="${PROJECT_SOURCE_DIR}/scenarios"
    VLEADER_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
    VLEADER_BINARY="$<TARGET_FILE:vleader>"
    VLEADER_SHARED_MESHES="${PROJECT_SOURCE_DIR}/tests/data/meshes")
  vleader_warnings(${name})
  set(_env "")
  set(_timeout 600)
  if(VLEADER_SANITIZE)
    # Leaks inside third-party drivers are not ours (sanitizer/lsan.supp says which and why).
    set(_env ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer/lsan.supp:print_suppressions=0")
    # Instrumented Ipopt callbacks and distance queries run 3–5× slower; the statistics batches
    # of the integration tests need more than the Release budget.
    set(_timeout 3600)
  endif()
  set(_labels "")
  if(_opt_LABEL)
    set(_labels LABELS ${_opt_LABEL})
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES TIMEOUT ${_timeout} ${_env} ${_labels})
endfunction()

set(_all vleader::common vleader::scene vleader::results vleader::planner vleader::scenarios vleader::render vleader::importers)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/unit/common test_common vleader::common)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/unit/scene test_scene vleader::scene)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/unit/results test_results vleader::results)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/unit/planner test_planner vleader::planner)
# The QP solver of the SQP backend is private to planner/ and tested on its own.
target_include_directories(test_planner PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
# Hock & Schittkowski's problems 1–119 and an independent KKT check: the outside test set of
# the solver backends.
add_library(vleader_test_hs STATIC support/hock_schittkowski.cpp support/hock_schittkowski_61_119.cpp
            support/kkt_check.cpp)
target_include_directories(vleader_test_hs PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(vleader_test_hs PUBLIC vleader::planner Eigen3::Eigen)
vleader_warnings(vleader_test_hs)
target_link_libraries(test_planner PRIVATE vleader_test_hs)
# The leader Hessian's test sets its problems up from the shipped scenarios as `vleader plan` does.
target_link_libraries(test_planner PRIVATE vleader::scenarios)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/unit/scenarios test_scenarios vleader::scenarios)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/unit/render test_render vleader::render)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/unit/importers test_importers vleader::importers)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/integration test_integration ${_all})
# The tests read the YAML files vleader writes for other programs (the MRS bundle's configs) and
# edit scenarios key by key (the schema test) with a real YAML parser.
find_package(yaml-cpp 0.7 REQUIRED)
target_link_libraries(test_integration PRIVATE yaml-cpp)
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/golden test_golden ${_all})
# Seeded hostile variants of every shipped scenario and map through the loader and the binary
# (label `fuzz`, docs/scenario-format.md "Hostile input").
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/fuzz test_fuzz vleader::scenarios LABEL fuzz)
# Every file of Debian's assimp-testmodels corpus and every mesh of the repository through
# `vleader import` under time and memory limits (label `corpus`; the corpus chunks are skipped
# when the package is not installed: scripts/setup installs it, docs/import.md "Budgets").
set(VLEADER_ASSIMP_MODELS "/usr/share/assimp/models" CACHE PATH "assimp test-model corpus for the corpus test")
vleader_test_folder(${CMAKE_CURRENT_SOURCE_DIR}/corpus test_corpus vleader::common LABEL corpus)
if(TARGET test_corpus)
  target_compile_definitions(test_corpus PRIVATE VLEADER_ASSIMP_MODELS="${VLEADER_ASSIMP_MODELS}")
endif()
foreach(t test_integration test_golden test_fuzz test_corpus)
  if(TARGET ${t})
    add_dependencies(${t} vleader)
  endif()
endforeach()

# A statistics batch on a real single-node Slurm started by the test itself (label `slurm`;
# skipped when Debian's slurm-wlm and munge are not installed: scripts/setup installs them).
add_test(NAME SlurmStats.ArrayBatchMatchesTheLocalBatch
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm/slurm_stats_test.sh $<TARGET_FILE:vleader> ${PROJECT_SOURCE_DIR})
set_tests_properties(SlurmStats.ArrayBatchMatchesTheLocalBatch PROPERTIES LABELS slurm SKIP_RETURN_CODE 77 TIMEOUT 900)

# Every shipped scenario's results byte for byte against recorded digests (label `outputs`;
# skipped on a CPU whose libm kernels differ from the recording machine's).
add_test(NAME Outputs.MatchTheRecordedDigests
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/outputs/output_digest_test.sh $<TARGET_FILE:vleader> ${PROJECT_SOURCE_DIR})
set_tests_properties(Outputs.MatchTheRecordedDigests PROPERTIES LABELS outputs SKIP_RETURN_CODE 77 TIMEOUT 600)

# The install tree as a user gets it (label `install`): `cmake --install` into a temporary prefix,
# a consumer project built with find_package(vleader), the installed program finding its
# scenarios relative to itself; and the Debian package that `cpack -G DEB` builds.
add_test(NAME Install.ConsumerProjectAndInstalledScenarios
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR})
add_test(NAME Install.DebianPackageBuilds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/package_test.sh ${PROJECT_BINARY_DIR})
set_tests_properties(Install.ConsumerProjectAndInstalledScenarios Install.DebianPackageBuilds PROPERTIES
  LABELS install TIMEOUT 900)
