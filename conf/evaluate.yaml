# scrl evaluate run=runs/3v3_nfs/seed0 games=1000 opponent=builtin
# Keys and types: starcraft_rl.config.EvaluateConfig.
defaults:
  - evaluate_schema
  - _self_
  # evaluation writes no files: no log file, no outputs/ folder, no .hydra/ copy of the config
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: evaluate
  help:
    app_name: scrl evaluate
    header: "scrl evaluate: play a trained run's greedy agent against a scripted player and report the win rate"
    footer: "example: scrl evaluate run=runs/3v3_nfs/seed0 games=1000 opponent=builtin"
    template: |-
      ${hydra.help.header}

      usage: scrl evaluate [key=value ...] [--cfg job]

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
