"""Plots of cablebody results, one module per analysis (imports matplotlib when used)."""
