# scrl calibration                                   (make calibration: into results/calibration.md)
# scrl calibration games=200 out=/tmp/calibration.md (a quick look)
# Keys and types: starcraft_rl.config.CalibrationConfig.
defaults:
  - calibration_schema
  - _self_
  # the calibration writes only its table: no log file, no outputs/ folder, no .hydra/ copy
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: calibration
  help:
    app_name: scrl calibration
    header: "scrl calibration: every scripted player (and the evader) against builtin, as a markdown table"
    footer: "example: scrl calibration games=200 out=/tmp/calibration.md"
    template: |-
      ${hydra.help.header}

      usage: scrl calibration [key=value ...] [--cfg job]

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
