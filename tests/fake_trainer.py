"""A stand-in for ``scrl train`` in the sweep tests: ``fake_trainer.py train key=value ... hydra.run.dir=D``.

Writes a fake run (games.csv, summary.json) to D, or fails with exit 3 and a last log line when D
ends with ``$FAKE_TRAINER_FAIL`` (e.g. ``3v3_sarsa/seed1``). Prints its thread settings for the log.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).parent))
from fakeruns import bernoulli_games, write_fake_run


def main(argv: list[str]) -> int:
    assert argv[0] == "train", argv
    kv = dict(a.split("=", 1) for a in argv[1:])
    folder = Path(kv["hydra.run.dir"])
    print(
        f"OMP_NUM_THREADS={os.environ.get('OMP_NUM_THREADS')} NUMBA_NUM_THREADS={os.environ.get('NUMBA_NUM_THREADS')}"
    )
    print(f"argv {' '.join(argv)}")
    fail = os.environ.get("FAKE_TRAINER_FAIL")
    if fail and folder.as_posix().endswith(fail):
        print("RuntimeError: the fake trainer was told to fail")
        return 3
    if "init" in kv and not Path(kv["init"], "summary.json").exists():
        print(f"init folder {kv['init']} has no finished run")
        return 4
    games = int(kv["games"])
    write_fake_run(
        folder,
        bernoulli_games(games, 0.5, int(kv["seed"])),
        kv["scenario"],
        kv["algo"],
        int(kv["seed"]),
        init=kv.get("init"),
        opponent=kv["opponent"],
    )
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
