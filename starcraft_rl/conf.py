"""Where the Hydra configs live, and how Hydra knows the structured configs behind them.

``conf/`` (beside the package in a checkout or an editable install) holds one ``<command>.yaml`` per
command over the dataclass ``SCHEMAS`` names (registered in Hydra's ConfigStore as
``<command>_schema``), the learner files ``conf/algo/``, the experiments ``conf/experiment`` (a link to
the repository's ``experiments/``) and the ablation variants ``conf/ablation/``. The command line
(cli/) and the studies that compose ``scrl train``'s config for their runs (sweep/) both read them
from here; ``one_line`` condenses Hydra's and OmegaConf's errors for both.
"""

from __future__ import annotations

from pathlib import Path

from starcraft_rl import config
from starcraft_rl.config import UsageError
from starcraft_rl.registry import AGENT_PLAYERS, LEARNERS, SCRIPTS
from starcraft_rl.run import layout

SCHEMAS: dict[str, type] = {
    "duel": config.DuelConfig,
    "train": config.TrainConfig,
    "evaluate": config.EvaluateConfig,
    "inspect": config.InspectConfig,
    "report": config.ReportConfig,
    "replay": config.ReplayConfig,
    "sweep": config.SweepConfig,
    "ablations": config.AblationsConfig,
    "calibration": config.CalibrationConfig,
    "unit-types": config.UnitTypesConfig,
    "publish": config.PublishConfig,
}
"""each command's structured config: conf/<command>.yaml's defaults name ``<command>_schema``"""


def conf_dir() -> Path:
    """The ``conf/`` folder: beside the package in a checkout or an editable install."""
    here = Path(__file__).resolve().parent  # the package folder
    for candidate in (here.parent / "conf", here / "conf"):
        if (candidate / "duel.yaml").is_file():
            return candidate
    raise UsageError(
        f"cannot find the config folder conf/ beside {here}: run from a checkout (pip install -e .)"
    )


def algo_choices() -> tuple[str, ...]:
    """The learners (registry.LEARNERS), each selected by its conf/algo/<name>.yaml."""
    return tuple(sorted(LEARNERS))


PLAYERS_RESOLVER = "scrl.players"
"""``${scrl.players:}``: every player a duel may name, from the registry (conf/duel.yaml's help)"""


def players() -> str:
    """The players ``scrl duel`` takes, as its help lists them: the scripts, then the agent's own."""
    return ", ".join([*SCRIPTS, *(f"{name} (blue only)" for name in AGENT_PLAYERS)])


def register_configs() -> None:
    """Every command's structured config in Hydra's ConfigStore (``<command>_schema``), the resolvers
    conf/train.yaml names its run folders with (run/layout.py ``${scrl.experiment:...}``) and the one
    of the players' list in conf/duel.yaml's help (``${scrl.players:}``)."""
    from hydra.core.config_store import ConfigStore  # hydra: only when a config is composed
    from omegaconf import OmegaConf

    layout.register_resolvers()
    if not OmegaConf.has_resolver(PLAYERS_RESOLVER):
        OmegaConf.register_new_resolver(PLAYERS_RESOLVER, players)
    store = ConfigStore.instance()
    for name, schema in SCHEMAS.items():
        store.store(name=f"{name}_schema", node=schema)


def experiment_choices() -> tuple[str, ...]:
    """The experiments: one file each in conf/experiment/ (the repository's experiments/ folder)."""
    return tuple(sorted(p.stem for p in (conf_dir() / "experiment").glob("*.yaml")))


def one_line(ex: BaseException) -> str:
    """Condense a Hydra/OmegaConf exception (and its cause) to one line without Hydra's boilerplate."""
    parts: list[str] = []
    seen: BaseException | None = ex
    while seen is not None and len(parts) < 3:
        for line in str(seen).splitlines():
            line = line.strip()
            if line and not line.startswith(("See https://", "Set the environment variable")):
                if line not in parts:
                    parts.append(line)
                break
        seen = seen.__cause__
    full_key = getattr(ex.__cause__, "full_key", None) or getattr(ex, "full_key", None)
    text = ": ".join(parts) or type(ex).__name__
    if full_key and str(full_key) not in text:
        text += f" (key '{full_key}')"
    return text


EXPERIMENT_FREE = ("games", "opponent", "seed", "runs", "algo.precision")
"""keys an experiment file sets but leaves to the command line: the sweep's and the ablations' knobs
(``games=``, ``opponent=``), which seed and where, and the networks' arithmetic (float32 to go faster)"""
EXPERIMENT_NAMED_BY = ("scenario", "algo.name", "init")
"""what an experiment's name stands for (run/layout.py ``experiment_name``: the scenario, the learner,
and whether it starts from another run), fixed even where the file leaves a key at its default"""


def experiment_fixes(name: str) -> dict[str, object]:
    """``{key: value}`` that ``experiment=<name>`` fixes: every key its file sets (a group it overrides,
    ``override /algo: nfs``, as the group's ``<group>.name``), less EXPERIMENT_FREE, and every key of
    EXPERIMENT_NAMED_BY, at TrainConfig's default where the file does not set it (``init: null`` for
    an experiment that starts from scratch). Values are as written (``init`` may be an interpolation)."""
    import dataclasses

    import yaml

    data = yaml.safe_load((conf_dir() / "experiment" / f"{name}.yaml").read_text()) or {}
    fixed: dict[str, object] = {}
    for entry in data.pop("defaults", None) or []:
        if isinstance(entry, dict):
            for group, choice in entry.items():
                group = group.split()[-1].lstrip("/")  # "override /algo" -> "algo"
                if group != "_self_":
                    fixed[f"{group}.name"] = choice

    def flat(d: dict, prefix: str = "") -> None:
        for key, value in d.items():
            if isinstance(value, dict):
                flat(value, f"{prefix}{key}.")
            else:
                fixed[prefix + str(key)] = value

    flat(data)
    defaults = dataclasses.asdict(config.TrainConfig())
    for key in EXPERIMENT_NAMED_BY:
        if key not in fixed:
            value: object = defaults
            for part in key.split("."):
                value = value[part]  # type: ignore[index]
            fixed[key] = value
    return {key: value for key, value in fixed.items() if key not in EXPERIMENT_FREE}
