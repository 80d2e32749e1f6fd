format: floquet-model/1
period: 3.141592653589793
parameters: {q: 1}
states: [x]
A:
  constant: [["(((((((((((((((((((((((((((((((((q)))))))))))))))))))))))))))))))))"]]
