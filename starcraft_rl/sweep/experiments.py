"""The experiments: the Hydra experiment configs of ``experiments/`` (``conf/experiment``), as ``scrl train``
composes them.

Each file is a ``# @package _global_`` override of conf/train.yaml, so ``scrl train experiment=<name>
seed=<k>`` runs it by hand; the sweep composes the same config (with its ``games``/``opponent`` if given)
to learn what each runs and which runs must finish first: an experiment whose ``init`` names a run under
the runs root (``init: ${runs}/3v3_nfs/seed${seed}``) starts from that experiment's run of the same seed.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from starcraft_rl.conf import conf_dir, experiment_choices, one_line, register_configs

_ROOT = "@runs"
"""a stand-in runs root, so that an ``init`` under the real one can be told from any other path"""


@dataclass(frozen=True)
class Experiment:
    """One experiment file, with the sweep's overrides applied: what every seed of it runs."""

    name: str
    """the file's stem, e.g. ``6v6_incremental_sarsa``; its runs are ``<runs>/<name>/seed<k>``"""
    scenario: str
    algo: str
    games: int
    opponent: str
    init_from: str | None = None
    """the experiment whose run of the same seed (same runs root) starts this one (Sec. III-F)"""
    init: str | None = None
    """a fixed run folder that starts every seed, when ``init`` is not a run of the sweep"""
    config: Any = field(default=None, compare=False, repr=False)
    """the composed TrainConfig (seed 0's; ``init`` as above): what a run folder's identity is
    compared with (plan.folder_state)"""


def experiment_names() -> tuple[str, ...]:
    """Every experiment file's name (conf/experiment/*.yaml)."""
    return experiment_choices()


def _init_run(init: str | None, seed: int) -> tuple[str | None, str | None]:
    """(experiment of the sweep's run that ``init`` names, or None; ``init`` itself when it is another path)."""
    if init is None:
        return None, None
    parts = Path(init).parts
    if len(parts) == 3 and parts[0] == _ROOT and parts[2] == f"seed{seed}":
        return parts[1], None
    return None, init


def load_experiments(
    names: Sequence[str] | None = None, overrides: Sequence[str] = ()
) -> dict[str, Experiment]:
    """The named experiments (default: all) composed as ``scrl train experiment=<name> *overrides`` composes
    them, and checked with scrl train's own checks. Raises ValueError in one line naming the experiment
    and the bad value. Returned in plan order: those with no init from the sweep first, sorted by name."""
    from hydra import compose, initialize_config_dir
    from hydra.core.global_hydra import GlobalHydra
    from hydra.errors import HydraException
    from omegaconf import OmegaConf
    from omegaconf.errors import OmegaConfBaseException

    known = experiment_names()
    names = list(known if names is None else names)
    unknown = [n for n in names if n not in known]
    if unknown:
        raise ValueError(f"unknown experiments {', '.join(unknown)}; known: {', '.join(known)}")
    register_configs()
    found: dict[str, Experiment] = {}
    GlobalHydra.instance().clear()
    try:
        with initialize_config_dir(config_dir=str(conf_dir()), version_base="1.3"):
            for name in names:
                try:
                    cfg = compose("train", overrides=[f"experiment={name}", f"runs={_ROOT}", *overrides])
                    init_from, fixed = _init_run(cfg.init, cfg.seed)
                    if init_from is not None:
                        cfg.seed = cfg.seed + 1  # init must follow the seed: the same seed's run
                        if _init_run(cfg.init, cfg.seed)[0] != init_from:
                            raise ValueError(
                                f"init={cfg.init} must name the run of the same seed (seed${{seed}})"
                            )
                        cfg.seed = cfg.seed - 1
                    obj = OmegaConf.to_object(cfg)
                except (HydraException, OmegaConfBaseException) as e:
                    raise ValueError(f"experiment {name}: {one_line(e)}") from None
                except ValueError as e:
                    raise ValueError(f"experiment {name}: {e}") from None
                try:
                    obj.check()  # with its init as composed (under the stand-in root): it has one
                except ValueError as e:
                    raise ValueError(f"experiment {name}: {e}") from None
                obj.init = fixed  # a run of the sweep need not exist yet
                found[name] = Experiment(
                    name, obj.scenario, obj.algo.name, obj.games, obj.opponent, init_from, fixed, obj
                )
    finally:
        GlobalHydra.instance().clear()
    for exp in found.values():
        if exp.init_from is not None and exp.init_from not in known:
            raise ValueError(
                f"experiment {exp.name}: its init names {exp.init_from}, which is no experiment here"
            )
    order = sorted(found.values(), key=lambda e: (e.init_from is not None, e.name))
    return {e.name: e for e in order}


def select(experiments: dict[str, Experiment], names: Sequence[str] | None) -> dict[str, Experiment]:
    """The named experiments plus those their runs start from (an incremental run needs its 3v3 run), in
    ``experiments``' order; all of them when ``names`` is empty. ValueError for an unknown name."""
    if not names:
        return dict(experiments)
    unknown = [n for n in names if n not in experiments]
    if unknown:
        raise ValueError(f"unknown experiments {', '.join(unknown)}; known: {', '.join(experiments)}")
    wanted, todo = set(), list(names)
    while todo:
        name = todo.pop()
        if name not in wanted:
            wanted.add(name)
            if experiments[name].init_from:
                todo.append(experiments[name].init_from)
    return {k: v for k, v in experiments.items() if k in wanted}
