# Regression cases (labelled `regression`): short deterministic runs compared with
# reference_data/ on a tight and a physics tier. See reference_data/README.md.

# The whole pipeline on the quick preset (issue 6): labelled slow, so that the sanitizer
# build skips it (it takes about a minute in release).
add_test(NAME pipeline.quick_reproduce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_quick_reproduce.sh $<TARGET_FILE:saltation>
                 ${CMAKE_BINARY_DIR}/quick-reproduction)
set_tests_properties(pipeline.quick_reproduce PROPERTIES LABELS "pipeline;slow" TIMEOUT 1200)
