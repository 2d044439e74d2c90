"""Post-processing of fdc results: figures, summary statistics and export (FDC's RESULTS and
RESPLOT, spec 06 §6.5).

Every plotting function returns a `matplotlib.figure.Figure` built without pyplot's global
state, so notebooks and scripts can restyle, combine and save them:

    from fdc_cli.formats.hdf5_results import read_results
    from fdc_cli.postprocessing import plots

    res = read_results("oloop1.h5")
    fig = plots.time_history(res, ["V", "alpha", "outputs/C*"], deg=True)
    fig.savefig("oloop1.png")

Modules: `plots` (time histories, FDC's four standard figures, presets, run comparison,
ensembles; built from `runs`, `selection`, `presets`, `events`, `mode_bands` (autopilot modes
as named bands), `labels` (event labels that never overlap), `ticks` (plain tick labels, the
minimum span of flat signals) and `figure_files`), `campaign_plots` (campaign summaries),
`analysis_plots` (trim curve, pole map, Bode, step and impulse responses), `statistics` (min,
max, mean, final value per signal), `export` and `export_files` (CSV, JSON, MAT, netCDF,
Parquet), `report` and `html_page` (the `fdc report` pages), `user_config` (the user's
config.toml), `schema_doc` (the scenario-file reference generated from the JSON Schema),
`doc_figures` (the figures of the documentation, `make docs`).
"""
