# The undamped Mathieu equation x'' + (a - 2 q cos 2t) x = 0 as a parametric model: the example of
# the stability chart (a, q). omega = 2 rad/s, so P = pi. Try:
#   floquet exponents mathieu-chart.yaml --set a=1.2 --set q=0.6
format: floquet-model/1
name: mathieu-chart
omega: 2
parameters: {a: 1.0, q: 0.2}
states: [x, v]
A:
  constant: [[0, 1], ["-a", 0]]
  harmonics:
    - order: 1
      cos: [[0, 0], ["2*q", 0]]
