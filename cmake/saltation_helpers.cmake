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

# saltation_add_unit_test(<name> SOURCES ... DEPS ... [LABELS slow ...])
#   One GoogleTest executable per component, labelled `unit`. Without extra labels each
#   test case is discovered as its own CTest test; with extra labels (e.g. `slow`) the
#   executable is one CTest test, because gtest_discover_tests cannot carry a label list.
function(saltation_add_unit_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest_main)
  if(ARG_LABELS)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS "unit;${ARG_LABELS}")
  else()
    gtest_discover_tests(${name} PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)
  endif()
endfunction()
