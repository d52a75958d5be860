saltation_add_unit_test(test_contact SOURCES test_restitution.cpp test_contact_forces.cpp
                        test_contact_params.cpp DEPS saltation::contact)
