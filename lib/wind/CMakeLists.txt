saltation_add_component(wind SOURCES drag.cpp wind_params.cpp wind_profile.cpp profile_table.cpp coupled_wind.cpp bed_height.cpp
                        slab_params.cpp slab_partition.cpp slab_wind.cpp
                        PUBLIC_DEPS saltation::core PRIVATE_DEPS fmt::fmt)
