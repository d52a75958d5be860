saltation_add_component(core SOURCES random.cpp grain_sizes.cpp particle_state.cpp
                        PUBLIC_DEPS Eigen3::Eigen)
