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
target_link_libraries(saltation PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                      tomlplusplus::tomlplusplus Threads::Threads)
target_compile_definitions(saltation PRIVATE SALTATION_VERSION="${PROJECT_VERSION}"
                           SALTATION_GIT_COMMIT="${SALTATION_GIT_COMMIT}"
                           SALTATION_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
                           SALTATION_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
                           SALTATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           SALTATION_COMPILE_FLAGS="${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${SALTATION_BUILD_TYPE_UPPER}} -ffp-contract=off")
