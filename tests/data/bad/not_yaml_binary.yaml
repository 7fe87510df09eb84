‰PNG

