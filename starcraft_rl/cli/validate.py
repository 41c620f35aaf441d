"""The command line's overrides: their keys and the types of their values, checked against a
command's structured config before Hydra runs, and Hydra's and OmegaConf's errors condensed to
one line (starcraft_rl/conf.py ``one_line``). The values themselves are checked by each config's own
``check()`` (config.py).

A problem is raised as ``UsageError`` whose message is one line naming the bad key or value and
what is allowed; ``scrl`` prints it as ``error: <message>`` and exits with status 2.
"""

from __future__ import annotations

import dataclasses
import itertools
import os
import typing
from pathlib import Path
from typing import Any

from starcraft_rl.config import UsageError, one_of

__all__ = ["MAX_SWEEP_JOBS", "UsageError", "check_experiment", "check_override", "unreadable_override"]

MAX_SWEEP_JOBS = 200  # a multirun sweep larger than this is checked only for its first jobs


# --- command-line overrides ---------------------------------------------------------------------
def _field_types(schema: type) -> dict[str, Any]:
    return typing.get_type_hints(schema)


def _expected(tp: Any) -> tuple[Any, bool]:
    """(base type, None allowed) of a field annotation."""
    args = typing.get_args(tp)
    if typing.get_origin(tp) is typing.Union and type(None) in args:
        rest = [a for a in args if a is not type(None)]
        return (rest[0] if len(rest) == 1 else Any), True
    return tp, False


def _check_type(key: str, value: Any, tp: Any) -> None:
    base, nullable = _expected(tp)
    if value is None:
        if nullable:
            return
        raise UsageError(f"{key}=null: a value is required here")
    if base is bool:
        if not isinstance(value, bool):
            raise UsageError(f"{key}={value!r} is not a boolean (true or false)")
    elif base is int:
        if isinstance(value, float) and value.is_integer():  # 1e4, 1.0: OmegaConf refuses to merge them
            raise UsageError(f"{key}={value!r}: an integer is expected, written in digits (e.g. {key}={int(value)})")
        if isinstance(value, bool) or not isinstance(value, int):
            raise UsageError(f"{key}={value!r} is not an integer")
    elif base is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise UsageError(f"{key}={value!r} is not a number")
    elif base is str and isinstance(value, (list, dict)):
        raise UsageError(f"{key}={value!r} is not a single value")


def _values(override: Any) -> list[Any]:
    if override.is_sweep_override():
        return list(itertools.islice(override.sweep_iterator(), MAX_SWEEP_JOBS))
    return [override.value()]


def check_override(command: str, schema: type, groups: dict[str, tuple[str, ...]], override: Any) -> None:
    """Check one parsed override's key (a field of ``schema`` or a group) and the type of its value."""
    key = override.key_or_group
    if key == "hydra" or key.startswith(("hydra.", "hydra/")):
        return  # Hydra's own settings: Hydra checks them (hydra.run.dir=... and the like)
    if override.is_delete():
        raise UsageError(f"~{key}: keys of scrl {command} cannot be deleted; set a value instead")
    if key in groups:
        for value in _values(override):
            one_of(key, value, groups[key])
        return
    node: Any = schema
    parts = key.split(".")
    for depth, part in enumerate(parts):
        types = _field_types(node)
        if part not in types:
            where = ".".join(parts[:depth])
            allowed = ", ".join(sorted(set(types) | (set(groups) if depth == 0 else set())))
            scope = f"scrl {command}" if depth == 0 else f"'{where}'"
            raise UsageError(f"unknown key '{key}' for {scope}; allowed: {allowed}")
        tp = types[part]
        if depth < len(parts) - 1:
            if not dataclasses.is_dataclass(tp):
                raise UsageError(f"unknown key '{key}': '{'.'.join(parts[: depth + 1])}' has no fields")
            node = tp
    if dataclasses.is_dataclass(tp):
        allowed = ", ".join(f"{key}.{f.name}" for f in dataclasses.fields(tp))
        raise UsageError(f"'{key}' is a group of settings; set one of {allowed}")
    for value in _values(override):
        _check_type(key, value, tp)


# --- what experiment= fixes ---------------------------------------------------------------------------
def _typed(overrides: list[str], key: str) -> str:
    """The override of ``overrides`` that set ``key`` (``algo=sarsa`` for ``algo.name``), as typed."""
    group = key[: -len(".name")] if key.endswith(".name") else None
    for text in reversed(overrides):
        name = text.split("=", 1)[0].lstrip("+~")
        if name == key or name == group:
            return text
    return ""


def check_experiment(cfg: Any, overrides: list[str]) -> None:
    """``scrl train experiment=<name> ...``: refuse an override that contradicts what the experiment's
    file fixes (conf.py ``experiment_fixes``), naming the key and the experiment, so that no run is
    filed under a name it is not. ``cfg``: the composed DictConfig; ``overrides``: the job's."""
    from omegaconf import OmegaConf

    from starcraft_rl.conf import experiment_fixes

    chosen = [o.split("=", 1)[1] for o in overrides if o.split("=", 1)[0].lstrip("+") == "experiment"]
    name = chosen[-1] if chosen else None
    if name in (None, "", "null"):
        return
    plain = OmegaConf.to_container(cfg, resolve=False)
    plain.pop("hydra", None)
    for key, raw in experiment_fixes(name).items():
        now = OmegaConf.select(cfg, key)
        probe = OmegaConf.create(plain)
        OmegaConf.update(probe, key, raw, force_add=True)
        expected = OmegaConf.select(probe, key)  # the file's value, its ${runs} and ${seed} resolved
        same = now == expected
        if key == "init" and now is not None and expected is not None:
            # the file names a run of one experiment and seed under the runs root; the same run of
            # another runs root (the ablations' incremental variants start from the default's, in
            # its own folder) is a start of the same kind, so the run is filed rightly
            same = Path(os.path.normpath(str(now))).parts[-2:] == Path(os.path.normpath(str(expected))).parts[-2:]
        if not same:
            typed = _typed(overrides, key) or f"{key}={now}"
            fixed = "null" if expected is None else expected
            raise UsageError(
                f"{typed}: experiment={name} fixes {key}={fixed} (its runs are filed as {name}); "
                f"leave {typed.split('=', 1)[0]} out"
                + (f" (or name its run of the same seed under another runs root, .../{Path(str(expected)).parts[-2]}/"
                   f"{Path(str(expected)).parts[-1]})" if key == "init" and expected is not None else "")
                + ", or leave out experiment= to file the run by its own settings"
            )


def unreadable_override(texts: list[str], parse: Any) -> str:
    """The one-line message for overrides Hydra's grammar cannot read (``out=my&file.png``,
    ``out=a[b.png``, a non-ASCII letter): the first that ``parse`` refuses alone, and how to quote it;
    "" if each reads alone."""
    for text in texts:
        try:
            parse([text])
        except Exception:  # noqa: BLE001 -- Hydra's lexer and parser errors alike
            key, sep, value = text.partition("=")
            if not sep:
                return f"{text!r} is not a key=value override"
            reason = ("the value cannot be read as it is written (characters such as & [ ] = or non-ASCII "
                      "letters need quotes)")
            if "'" in value:
                return f'{text}: {reason}: write {key}="{value}"'
            shell = f"\"{key}='{value}'\""
            return f"{text}: {reason}: write {key}='{value}', on the shell {shell}"
    return ""
