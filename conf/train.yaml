# scrl train algo=nfs scenario=3v3 seed=0 games=50000 opponent=focus_fire
# scrl train experiment=6v6_incremental_nfs seed=3   (a file of experiments/, exactly as the sweep runs it)
# One training run. Keys and types: starcraft_rl.config.TrainConfig; algo/ picks the learner, experiment/
# (a link to the repository's experiments/ folder) one of the paper's experiments.
defaults:
  - train_schema
  - algo: sarsa
  - _self_
  - experiment: null
  # Hydra's job log (train.log) would stay empty (nothing logs through logging): scrl train writes the
  # run's train.log itself, as a sweep's runs have it (starcraft_rl/cli: train_command)
  - override hydra/job_logging: disabled

hydra:
  run:
    # <runs>/<experiment>/seed<seed> (starcraft_rl/run/layout.py): the experiment= file's name, or else
    # <scenario>_<algo>, <scenario>_incremental_<algo> with init=. The seed is in the folder name;
    # rerunning the same command on the folder resumes it.
    dir: ${runs}/${scrl.experiment:${hydra.runtime.choices.experiment},${scenario},${algo.name},${init}}/seed${seed}
  sweep:
    # a multirun's jobs go to the same folders as single runs: subdir is absolute, so Hydra's join with
    # dir gives it alone, and dir holds only Hydra's multirun.yaml, where Hydra puts it by default
    # (multirun/DATE/TIME, ignored by git), not in the runs root among the runs
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${scrl.abspath:${runs}}/${scrl.experiment:${hydra.runtime.choices.experiment},${scenario},${algo.name},${init}}/seed${seed}
  job:
    name: train
  help:
    app_name: scrl train
    header: "scrl train: train the agent with online Sarsa (algo=sarsa), neural-fitted Sarsa (algo=nfs) or parameter-shared PPO (algo=ppo)"
    footer: "examples: scrl train algo=nfs scenario=3v3 seed=0   (run folder: runs/3v3_nfs/seed0; runs=... for another root)\n          scrl train experiment=6v6_incremental_nfs seed=3   (runs/6v6_incremental_nfs/seed3, from runs/3v3_nfs/seed3)"
    template: |-
      ${hydra.help.header}

      usage: scrl train [key=value ...] [--cfg job]
      == Config groups ==
      $APP_CONFIG_GROUPS
      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
