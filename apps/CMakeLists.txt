# The command-line program: parses files and flags into the library's structs.
add_executable(saltation main.cpp)
target_link_libraries(saltation PRIVATE saltation::core CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
target_compile_definitions(saltation PRIVATE SALTATION_VERSION="${PROJECT_VERSION}"
                           SALTATION_GIT_COMMIT="${SALTATION_GIT_COMMIT}")
