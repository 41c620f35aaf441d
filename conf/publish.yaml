# scrl publish runs=results/runs weights_seeds=[0]   (make publish, after a sweep into results/)
# Keys and types: starcraft_rl.config.PublishConfig.
defaults:
  - publish_schema
  - _self_
  # publish changes only the run folders under runs=: no log file, no outputs/ folder, no .hydra/ copy
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: publish
  help:
    app_name: scrl publish
    header: "scrl publish: compress every finished run's games.csv under runs=, keep weights.npz of some seeds"
    footer: "example: scrl publish runs=results/runs weights_seeds=[0]"
    template: |-
      ${hydra.help.header}

      usage: scrl publish runs=FOLDER [weights_seeds=[K,...]] [--cfg job]
      Refused, with nothing changed, while a run under runs= is unfinished.

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
