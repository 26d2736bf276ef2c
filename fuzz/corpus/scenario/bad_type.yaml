name: a
duration: [1, 2]
