saltation_add_component(contact SOURCES contact_params.cpp restitution.cpp contact_law.cpp contact_forces.cpp
                        PUBLIC_DEPS saltation::core saltation::neighbor PRIVATE_DEPS fmt::fmt)
