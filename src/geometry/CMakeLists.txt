ibdem_module(geometry DEPENDS ibdem_core)
