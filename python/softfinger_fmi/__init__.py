"""The paper's cases through the closed-loop FMU in fmpy, compared with the physics core
(``python -m softfinger_fmi.paper``). Sweeps, on this machine or a Dask cluster, are in the
``softfinger`` package (``python -m softfinger sweep``), which also has the FMU engine."""
