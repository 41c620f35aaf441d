"""A stand-in for ``scrl train`` in the sweep tests: ``fake_trainer.py train experiment=X seed=k ... runs=R``.

It composes the command's config as ``scrl train`` does (the experiment file, the overrides) and writes a
fake run (games.csv, summary.json) to the run folder Hydra names (hydra.run.dir), so a sweep that planned
another folder than Hydra's would fail its tests. Environment knobs:

- ``FAKE_TRAINER_FAIL=<suffix>``: fail with exit 3 and a last log line when the folder ends with it
  (e.g. ``3v3_sarsa/seed1``).
- ``FAKE_TRAINER_BLOCK_S=<seconds>[,<seconds>...]``: play in blocks of 100 games, one block every so many
  seconds (the k-th value for seed k, the last for the seeds after), each appended to games.csv; on
  SIGINT finish the block, save a "checkpoint" (``fake_checkpoint.json``) and exit 130, as ``scrl train``
  does; a rerun resumes from it. SIGTERM ends it at once (Python's default).

It writes its pid to ``<folder>/fake.pid`` and prints its thread settings and COLUMNS for the log.
"""

from __future__ import annotations

import json
import os
import signal
import sys
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from fakeruns import GAMES_COLUMNS, bernoulli_games, write_fake_run

BLOCK = 100


def compose(overrides: list[str]):
    from hydra import compose as hydra_compose
    from hydra import initialize_config_dir
    from omegaconf import OmegaConf, open_dict

    from starcraft_rl import conf

    conf.register_configs()
    with initialize_config_dir(config_dir=str(conf.conf_dir()), version_base="1.3"):
        cfg = hydra_compose("train", overrides=overrides, return_hydra_config=True)
    folder = Path(OmegaConf.select(cfg, "hydra.run.dir"))
    with open_dict(cfg):
        del cfg["hydra"]
    return OmegaConf.to_object(cfg), folder


def main(argv: list[str]) -> int:
    assert argv[0] == "train", argv
    cfg, folder = compose(argv[1:])
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "fake.pid").write_text(str(os.getpid()))
    print(
        f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')} NUMBA_NUM_THREADS={os.environ.get('NUMBA_NUM_THREADS')} "
        f"COLUMNS={os.environ.get('COLUMNS')}"
    )
    print(f"argv {' '.join(argv)}")
    fail = os.environ.get("FAKE_TRAINER_FAIL")
    if fail and folder.as_posix().endswith(fail):
        print("RuntimeError: the fake trainer was told to fail")
        return 3
    if cfg.init is not None and not Path(cfg.init, "summary.json").exists():
        print(f"init folder {cfg.init} has no finished run")
        return 4
    won = bernoulli_games(cfg.games, 0.5, cfg.seed)
    blocks = [float(x) for x in os.environ.get("FAKE_TRAINER_BLOCK_S", "0").split(",")]
    block_s = blocks[min(cfg.seed, len(blocks) - 1)]
    if block_s <= 0:
        write_fake_run(
            folder, won, cfg.scenario, cfg.algo.name, cfg.seed, init=cfg.init, opponent=cfg.opponent
        )
        return 0

    stop = []
    signal.signal(signal.SIGINT, lambda *_: stop.append(1))
    ckpt = folder / "fake_checkpoint.json"
    start = json.loads(ckpt.read_text())["next_game"] if ckpt.exists() else 0
    csv = folder / "games.csv"
    lines = csv.read_text().splitlines(keepends=True) if csv.exists() else []
    csv.write_text("".join(lines[: start + 1]) if lines else ",".join(GAMES_COLUMNS) + "\n")  # cut back
    print(f"fake training from game {start}")
    game = start
    while game < cfg.games:
        time.sleep(block_s)
        end = min(game + BLOCK, cfg.games)
        with open(csv, "a") as f:
            f.write("".join(f"{g},{won[g]},0,900,0,0,0.0,0.5\n" for g in range(game, end)))
        game = end
        ckpt.write_text(json.dumps({"next_game": game}))
        if stop and game < cfg.games:
            print(f"interrupted at game {game}: checkpoint saved")
            return 130
    write_fake_run(folder, won, cfg.scenario, cfg.algo.name, cfg.seed, init=cfg.init, opponent=cfg.opponent)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
