format: [floquet-model/1
period: {3
