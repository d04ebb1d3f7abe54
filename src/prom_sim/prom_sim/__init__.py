"""MuJoCo recreation of the PROM-Net paper's virtual setup: dataset generation in the ARM layout and a closed-
loop benchmark environment.
"""
