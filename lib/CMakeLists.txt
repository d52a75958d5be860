# Components form a tree (see ARCHITECTURE.md); each folder defines saltation::<name>.
set(SALTATION_COMPONENTS core neighbor contact integrate wind io analysis sim ensemble reproduction study space regression)
foreach(component IN LISTS SALTATION_COMPONENTS)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
set(SALTATION_COMPONENTS ${SALTATION_COMPONENTS} PARENT_SCOPE)
