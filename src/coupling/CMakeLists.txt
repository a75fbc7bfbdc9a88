# For now only the geometry: the IB kernels (ib/) are independent of the fluid solver's classes.
# The coupling library will link ibdem_dem and ibdem_fluid once it drives them.
# -fno-math-errno: the fraction kernels call sqrt on values known to be >= 0.
ibdem_module(coupling DEPENDS ibdem_geometry PRIVATE_OPTIONS -fno-math-errno)
