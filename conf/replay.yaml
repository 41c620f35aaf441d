# scrl replay scenario=3v3 blue=focus_fire red=builtin seed=0 game=0 out=replay.gif
# Keys and types: starcraft_rl.config.ReplayConfig.
defaults:
  - replay_schema
  - _self_
  # replay writes only out=...: no log file, no outputs/ folder, no .hydra/ copy of the config
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: replay
  help:
    app_name: scrl replay
    header: "scrl replay: record one game and render it"
    footer: "example: scrl replay scenario=3v3 blue=focus_fire red=builtin seed=0 game=0 out=replay.gif"
    template: |-
      ${hydra.help.header}

      usage: scrl replay [key=value ...] [--cfg job]

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
