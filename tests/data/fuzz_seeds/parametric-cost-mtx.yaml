# Fuzzer seed (tests/fuzz/fuzz_inputs.py): a parametric damped Mathieu model whose constant part
# of A is a Matrix Market coordinate file and whose B is a Matrix Market array file, with a cost.
format: floquet-model/1
name: fuzz-seed
period: 3.141592653589793
parameters: {q: 0.5, d: 0.1}
states: [x, v]
inputs: [u]
outputs: [y]
A:
  constant: {matrix-market: A0.mtx}
  harmonics:
    - order: 1
      cos: [[0, 0], ["2*q", 0]]
      sin: [[0, 0], ["-d*sin(q)", 0]]
B: {matrix-market: B.mtx}
C: [[1, 0]]
cost:
  Q: [[1, 0], [0, 1]]
  R: [[1]]
