saltation_add_component(contact SOURCES contact_params.cpp restitution.cpp contact_law.cpp contact_forces.cpp
                        pair_kernel.cpp
                        PUBLIC_DEPS saltation::core saltation::neighbor PRIVATE_DEPS fmt::fmt)
# The pair kernel's sqrt only sees r^2 > 0: without errno to set it is one instruction that
# the vectoriser can widen (with errno, GCC keeps a scalar call path and vectorises nothing).
# IEEE sqrt is correctly rounded either way, so the bits do not change.
set_source_files_properties(pair_kernel.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
