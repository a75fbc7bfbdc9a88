ibdem_module(fluid DEPENDS ibdem_grid OpenMP::OpenMP_CXX)
