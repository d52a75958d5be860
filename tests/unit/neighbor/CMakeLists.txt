saltation_add_unit_test(test_neighbor SOURCES test_cell_list.cpp test_verlet_list.cpp test_mover_aware_list.cpp test_mover_grid.cpp
                        DEPS saltation::neighbor)
