# The TOML face of the configuration lives in apps/ (the library never parses text); its
# tests compile that file directly.
saltation_add_unit_test(test_config_file SOURCES test_config_file.cpp ${PROJECT_SOURCE_DIR}/apps/config_file.cpp
                        DEPS saltation::sim tomlplusplus::tomlplusplus fmt::fmt)
target_include_directories(test_config_file PRIVATE ${PROJECT_SOURCE_DIR}/apps)
