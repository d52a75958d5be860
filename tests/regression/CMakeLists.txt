# Regression cases (labelled `regression`): short deterministic runs compared with
# reference_data/ on a tight and a physics tier. See reference_data/README.md.

# The whole pipeline on the quick preset (issue 6): labelled slow, so that the sanitizer
# build skips it (it takes about a minute in release).
add_test(NAME pipeline.quick_reproduce
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_quick_reproduce.sh $<TARGET_FILE:saltation>
                 ${CMAKE_BINARY_DIR}/quick-reproduction)
set_tests_properties(pipeline.quick_reproduce PROPERTIES LABELS "pipeline;slow" TIMEOUT 1200)

# A run killed with SIGKILL leaves its checkpoint intact and resumes bit-identically (issue 4).
add_test(NAME integration.kill_and_resume
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_kill_and_resume.sh $<TARGET_FILE:saltation>
                 ${CMAKE_BINARY_DIR}/kill-and-resume)
set_tests_properties(integration.kill_and_resume PROPERTIES LABELS "integration;slow" TIMEOUT 600)
