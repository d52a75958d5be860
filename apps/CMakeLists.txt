# The command-line program: parses files and flags into the library's structs.
# Each subcommand lives in cmd_<name>.cpp and registers itself (command_registry.hpp).
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(saltation ${app_sources})
string(TOUPPER "${CMAKE_BUILD_TYPE}" SALTATION_BUILD_TYPE_UPPER)
target_include_directories(saltation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(component IN LISTS SALTATION_COMPONENTS)
  if(TARGET saltation::${component})
    target_link_libraries(saltation PRIVATE saltation::${component})
  endif()
endforeach()
# The benchmarks' library (bench/CMakeLists.txt) for `saltation bench`.
target_link_libraries(saltation PRIVATE saltation::bench CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus Threads::Threads)
# Provenance compiled into the program (outputs record it). The commit is read at every
# build by cmake/git_commit.cmake into generated/git_commit.hpp.
set(git_commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/git_commit.hpp)
add_custom_target(saltation_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${git_commit_header}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_commit.cmake
  BYPRODUCTS ${git_commit_header}
  COMMENT "Reading the git commit for the program's provenance")
add_dependencies(saltation saltation_git_commit)
target_include_directories(saltation PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_definitions(saltation PRIVATE SALTATION_VERSION="${PROJECT_VERSION}"
                           SALTATION_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
                           SALTATION_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           SALTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SALTATION_COMPILE_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SALTATION_BUILD_TYPE_UPPER}} -ffp-contract=off")
