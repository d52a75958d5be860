# Regression cases (labelled `regression`): short deterministic runs compared with
# reference_data/ on a tight and a physics tier. See reference_data/README.md.
