"""The analyses of a finished run (docs/analysis.md), one module each; every module has
`NAME`, `run(run, out, **options) -> summary rows` and `main()` (its command line).

ANALYSES lists those analyze_run runs on one run folder, in order; gamma_max (several runs)
and mitigation (the mitigation run) are run on their own.
"""
NAMES = ["steady_state", "region_speeds", "snapshots", "void_fraction", "fluid_velocity",
         "force_network", "trajectories", "settled"]
