"""Python tools around the softfinger FMUs: scenario files as FMU start values, the paper's
cases through the closed-loop FMU (``python -m softfinger_fmi.paper``), and the same parameter
sweeps as ``softfinger sweep`` run through the FMU on a Dask cluster
(``python -m softfinger_fmi.dask_sweep``)."""
