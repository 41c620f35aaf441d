# scrl ablations                        (make ablations: the published table, into results/ablations)
# scrl ablations games=30 seeds=2 experiments=[3v3_sarsa] variants=[reward_scale_1]   (a quick look)
# Keys and types: starcraft_rl.config.AblationsConfig; each variant is a file of conf/ablation/.
defaults:
  - ablations_schema
  - _self_
  # the ablations write only their runs and the table: no log file, no .hydra/ copy here
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

# the study: every file of conf/ablation/, in the table's order (the baseline first)
variants:
  - default
  - end_reward_all
  - reward_scale_1
  - temperature_scaled
  - nfs_window_200
  - action_time_limit_24
  - timeout_reward_0
  - latency_0
  - builtin_nochase
  - output_init_random
  - timing_frame
  - formation_line
  - formation_columns
  - builtin_guard
  - incremental_output_zero
  - incremental_exploration_continued

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: ablations
  help:
    app_name: scrl ablations
    header: "scrl ablations: which of our free choices move the result, one changed at a time"
    footer: "examples: scrl ablations   (the published settings)\n          scrl ablations games=30 seeds=2 experiments=[3v3_sarsa] variants=[reward_scale_1]"
    template: |-
      ${hydra.help.header}

      usage: scrl ablations [key=value ...] [--cfg job]
      A rerun skips finished runs and resumes the others. Variants: conf/ablation/<name>.yaml.

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
