# scrl report runs=runs                     (the figures and Table II go beside the runs)
# scrl report runs=results/runs out=results  (redraw the published report)
# scrl report runs=runs games=2000          (every run over its first 2000 games: seeds of different lengths)
# Keys and types: starcraft_rl.config.ReportConfig.
defaults:
  - report_schema
  - _self_
  # report writes only under out=...: no log file, no outputs/ folder, no .hydra/ copy of the config
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

# by default the report goes into the runs folder it describes, never over another folder's report
out: ${runs}

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: report
  help:
    app_name: scrl report
    header: "scrl report: tables and figures from finished runs"
    footer: "examples: scrl report runs=runs   (writes to runs/)\n          scrl report runs=results/runs out=results"
    template: |-
      ${hydra.help.header}

      usage: scrl report [key=value ...] [--cfg job]

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
