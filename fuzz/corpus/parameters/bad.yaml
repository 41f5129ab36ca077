paramters: [1, 2
