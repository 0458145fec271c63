secret: 1
