"""Batch runs and campaigns: many scenarios in parallel processes (or on a Dask cluster), with
pass/fail checks, summaries and JUnit reports.

    work.py         work items, their statuses and exit codes, the worker function
    runner.py       the local process pool (crash isolation) and the choice local / Dask
    campaign.py     campaign files: grids, random and Latin-hypercube samples, seeds; planning
                    into ensembles and single runs; resumable execution
    summary.py      summary tables (CSV, JSON, HDF5)
    junit.py        JUnit XML reports
    distributed.py  execution on a Dask distributed cluster (optional extra `fdc[distributed]`)

Reference: docs/batch-and-campaigns.md. Nothing here imports the model at import time, so the
command line stays fast and worker processes start light.
"""
