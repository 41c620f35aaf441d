# scrl unit-types                       (make unit-types: the published study, into results/unit-types)
# scrl unit-types games=30 seeds=1 duel_games=20 eval_games=20 enemies=[zergling]   (a quick look)
# Keys and types: starcraft_rl.config.UnitTypesConfig; what is played: starcraft_rl/sweep/unit_types.py.
defaults:
  - unit-types_schema
  - _self_
  # the study writes only its runs, tables and figure: no log file, no .hydra/ copy here
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: unit-types
  help:
    app_name: scrl unit-types
    header: "scrl unit-types: marines learning against builtin armies of other unit types, each sized near even by a calibration duel"
    footer: "examples: scrl unit-types   (the published settings)\n          scrl unit-types games=30 seeds=1 duel_games=20 eval_games=20 enemies=[zergling]"
    template: |-
      ${hydra.help.header}

      usage: scrl unit-types [key=value ...] [--cfg job]
      A rerun skips finished runs and resumes the others.

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
