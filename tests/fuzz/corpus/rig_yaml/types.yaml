cameras: {serial: [1, {a: b}]}
wheels: 5
