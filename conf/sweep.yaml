# scrl sweep seeds=5 workers=2          (make reproduce-table2: the paper's experiments, then Table II)
# scrl sweep games=3000 seeds=2         (a quick version: -> outputs/sweep_3000games_2seeds)
# scrl sweep experiments=[6v6_nfs] dry_run=true   (the plan of one experiment, its 3v3 runs too)
# Keys and types: starcraft_rl.config.SweepConfig.
defaults:
  - sweep_schema
  - _self_
  # the sweep writes only its runs, sweep.json and the report: no log file, no .hydra/ copy here
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: sweep
  help:
    app_name: scrl sweep
    header: "scrl sweep: the paper's experiments x seeds as scrl train runs, then the report"
    footer: "examples: scrl sweep seeds=5 workers=2   (the published sweep, into results/)\n          scrl sweep games=3000 seeds=2 dry_run=true"
    template: |-
      ${hydra.help.header}

      usage: scrl sweep [key=value ...] [--cfg job]
      A rerun skips finished runs and resumes the others; a folder holding other runs is refused
      unless replace=true. launcher=submitit_slurm hands the runs to Hydra's launcher (docs/cluster.md).

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
