ibdem_module(grid DEPENDS ibdem_geometry OpenMP::OpenMP_CXX)
