# Benchmarks arrive with the step-rule issue.
