saltation_add_component(neighbor SOURCES cell_list.cpp verlet_list.cpp mover_aware_list.cpp mover_grid.cpp PUBLIC_DEPS saltation::core)
