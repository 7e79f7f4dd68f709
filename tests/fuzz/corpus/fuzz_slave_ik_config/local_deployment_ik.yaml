method: dls
damping: 0.05
max_iterations: 100
