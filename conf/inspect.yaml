# scrl inspect scenario=3v3 seed=0 frame=40 unit=0 out=grids.png
# Keys and types: starcraft_rl.config.InspectConfig.
defaults:
  - inspect_schema
  - _self_
  # inspect writes only out=...: no log file, no outputs/ folder, no .hydra/ copy of the config
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: inspect
  help:
    app_name: scrl inspect
    header: "scrl inspect: draw one unit's vision grids at one frame of a scripted game"
    footer: "example: scrl inspect scenario=3v3 seed=0 frame=40 unit=0 out=grids.png"
    template: |-
      ${hydra.help.header}

      usage: scrl inspect [key=value ...] [--cfg job]

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
