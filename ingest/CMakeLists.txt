# (nothing built here yet)
