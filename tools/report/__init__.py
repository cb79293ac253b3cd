"""The report of `ecosim report` (ecosim_report.py, run as a script, its modules beside it) and
results_views, which the table scripts of tools/ import as `from report import results_views`."""
