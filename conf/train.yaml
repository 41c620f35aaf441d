# scrl train algo=nfs scenario=3v3 seed=0 games=50000 opponent=focus_fire
# One training run. Keys and types: starcraft_rl.config.TrainConfig; algo/ picks the learner.
defaults:
  - train_schema
  - algo: sarsa
  - _self_

hydra:
  run:
    # the seed is in the folder name; rerunning the same command on the folder resumes it
    dir: runs/${scenario}/${algo.name}/seed${seed}
  sweep:
    dir: runs
    subdir: ${scenario}/${algo.name}/seed${seed}
  job:
    name: train
  help:
    app_name: scrl train
    header: "scrl train: train the agent with online Sarsa (algo=sarsa) or neural-fitted Sarsa (algo=nfs)"
    footer: "example: scrl train algo=nfs scenario=3v3 seed=0   (run folder: runs/3v3/nfs/seed0; hydra.run.dir=... to choose)"
    template: |-
      ${hydra.help.header}

      usage: scrl train [key=value ...] [--cfg job]
      == Config groups ==
      $APP_CONFIG_GROUPS
      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
