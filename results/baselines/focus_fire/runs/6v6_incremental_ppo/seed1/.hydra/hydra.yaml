hydra:
  run:
    dir: ${runs}/${scrl.experiment:${hydra.runtime.choices.experiment},${scenario},${algo.name},${init}}/seed${seed}
  sweep:
    dir: multirun/${now:%Y-%m-%d}/${now:%H-%M-%S}
    subdir: ${scrl.abspath:${runs}}/${scrl.experiment:${hydra.runtime.choices.experiment},${scenario},${algo.name},${init}}/seed${seed}
  launcher:
    _target_: hydra._internal.core_plugins.basic_launcher.BasicLauncher
  sweeper:
    _target_: hydra._internal.core_plugins.basic_sweeper.BasicSweeper
    max_batch_size: null
    params: null
  help:
    app_name: scrl train
    header: 'scrl train: train the agent with online Sarsa (algo=sarsa), neural-fitted
      Sarsa (algo=nfs) or parameter-shared PPO (algo=ppo)'
    footer: "examples: scrl train algo=nfs scenario=3v3 seed=0   (run folder: runs/3v3_nfs/seed0;\
      \ runs=... for another root)\n          scrl train experiment=6v6_incremental_nfs\
      \ seed=3   (runs/6v6_incremental_nfs/seed3, from runs/3v3_nfs/seed3)"
    template: '${hydra.help.header}


      usage: scrl train [key=value ...] [--cfg job]

      == Config groups ==

      $APP_CONFIG_GROUPS

      == Config (defaults) ==

      $CONFIG

      ${hydra.help.footer}'
  hydra_help:
    template: 'Hydra (${hydra.runtime.version})

      See https://hydra.cc for more info.


      == Flags ==

      $FLAGS_HELP


      == Configuration groups ==

      Compose your configuration from those groups (For example, append hydra/job_logging=disabled
      to command line)


      $HYDRA_CONFIG_GROUPS


      Use ''--cfg hydra'' to Show the Hydra config.

      '
    hydra_help: ???
  hydra_logging:
    version: 1
    formatters:
      simple:
        format: '[%(asctime)s][HYDRA] %(message)s'
    handlers:
      console:
        class: logging.StreamHandler
        formatter: simple
        stream: ext://sys.stdout
    root:
      level: INFO
      handlers:
      - console
    loggers:
      logging_example:
        level: DEBUG
    disable_existing_loggers: false
  job_logging:
    version: 1
    root:
      level: ERROR
    disable_existing_loggers: true
  env: {}
  mode: RUN
  searchpath: []
  callbacks: {}
  output_subdir: .hydra
  overrides:
    hydra:
    - hydra.mode=RUN
    task:
    - experiment=6v6_incremental_ppo
    - seed=1
    - opponent=focus_fire
    - runs=/work/scratch/baselines2_focus_fire/runs
  job:
    name: train
    chdir: null
    override_dirname: experiment=6v6_incremental_ppo,opponent=focus_fire,runs=/work/scratch/baselines2_focus_fire/runs,seed=1
    id: ???
    num: ???
    config_name: train
    env_set: {}
    env_copy: []
    config:
      override_dirname:
        kv_sep: '='
        item_sep: ','
        exclude_keys: []
  runtime:
    version: 1.3.8
    version_base: '1.3'
    cwd: /work/main
    config_sources:
    - path: hydra.conf
      schema: pkg
      provider: hydra
    - path: /work/main/conf
      schema: file
      provider: main
    - path: ''
      schema: structured
      provider: schema
    output_dir: /work/scratch/baselines2_focus_fire/runs/6v6_incremental_ppo/seed1
    choices:
      experiment: 6v6_incremental_ppo
      algo: ppo
      hydra/env: default
      hydra/callbacks: null
      hydra/job_logging: disabled
      hydra/hydra_logging: default
      hydra/hydra_help: default
      hydra/help: default
      hydra/sweeper: basic
      hydra/launcher: basic
      hydra/output: default
  verbose: false
