method: dls
damping: 3.5
