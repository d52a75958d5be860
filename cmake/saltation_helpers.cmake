# saltation_add_component(<name> SOURCES ... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
#   Defines the library target saltation_<name> with alias saltation::<name>; headers are
#   included as "<name>/header.hpp" from lib/.
function(saltation_add_component name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(saltation_${name} STATIC ${ARG_SOURCES})
  add_library(saltation::${name} ALIAS saltation_${name})
  target_include_directories(saltation_${name} PUBLIC ${PROJECT_SOURCE_DIR}/lib)
  target_link_libraries(saltation_${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# saltation_add_unit_test(<name> SOURCES ... DEPS ...)
#   One GoogleTest executable per component, discovered by CTest and labelled `unit`.
function(saltation_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  gtest_discover_tests(${name} PROPERTIES LABELS "unit;${ARG_LABELS}" DISCOVERY_TIMEOUT 60)
endfunction()
