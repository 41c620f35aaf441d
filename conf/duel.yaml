# scrl duel scenario=3v3 blue=attack_closest red=focus_fire games=10000 seed=0
# Scripted players against each other. Keys and types: starcraft_rl.config.DuelConfig.
defaults:
  - duel_schema
  - _self_
  # a duel writes no files: no log file, no outputs/ folder, no .hydra/ copy of the config
  - override hydra/job_logging: disabled
  - override hydra/hydra_logging: disabled

hydra:
  run:
    dir: .
  output_subdir: null
  job:
    name: duel
  help:
    app_name: scrl duel
    header: "scrl duel: play scripted players against each other and report the win rate"
    footer: "example: scrl duel scenario=3v3 blue=attack_closest red=focus_fire games=10000 seed=0"
    template: |-
      ${hydra.help.header}

      usage: scrl duel [key=value ...] [--cfg job]
      players: ${scrl.players:}
      scenario: NvM, e.g. 3v3, 6v6, 12v12, 5v6

      == Config (defaults) ==
      $CONFIG
      ${hydra.help.footer}
