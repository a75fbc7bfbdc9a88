# -fno-math-errno: the contact loops call sqrt on values known to be >= 0 and never read errno,
# so the compiler may inline sqrt and hoist loop-invariant ones.
ibdem_module(dem DEPENDS ibdem_geometry PRIVATE_OPTIONS -fno-math-errno)
