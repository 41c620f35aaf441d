"""The paper's experiments (Sec. IV) as one planned, printed, resumable sweep of ``scrl train`` runs.

``scrl sweep seeds=5 workers=2`` (``make reproduce-table2``, config.py SweepConfig) composes
every experiment of ``experiments/`` as ``scrl train experiment=<name>`` does, turns each (experiment, seed)
into one ``scrl train experiment=<name> seed=<k> runs=<out>/runs`` (exactly the by-hand command), and runs
them ``workers`` at a time; the incremental runs wait for the 3v3 run they start from. Then ``scrl report``.
A rerun skips finished runs and resumes the others from their checkpoints; ``<out>/sweep.json`` records
each sitting. ``launcher=submitit_slurm`` hands the same runs to Hydra's launcher (docs/cluster.md).

One module per job: ``experiments`` (the files, composed), ``plan`` (runs, commands, what their folders
hold), ``pool`` (the local child processes and their stopping), ``launcher`` (Hydra launchers),
``sittings`` (sweep.json), ``display`` (the plan as printed, progress and ETA), ``cli`` (``scrl sweep``:
``run_sweep``); ``ablations`` (``scrl ablations``, make ablations) runs one-at-a-time variants of our free
choices (conf/ablation/) through the same plan states, pool, display and sittings.
"""

from starcraft_rl.sweep.cli import default_out, prepare, run_sweep
from starcraft_rl.sweep.experiments import Experiment, experiment_names, load_experiments, select
from starcraft_rl.sweep.launcher import execute_with_launcher, multirun_commands
from starcraft_rl.sweep.plan import FolderState, Run, folder_state, plan
from starcraft_rl.sweep.pool import Outcome, Result, StopSignals, TrainProcess, execute
from starcraft_rl.sweep.sittings import Sitting, SittingLog

__all__ = [
    "Experiment",
    "FolderState",
    "Outcome",
    "Result",
    "Run",
    "Sitting",
    "SittingLog",
    "StopSignals",
    "TrainProcess",
    "default_out",
    "execute",
    "execute_with_launcher",
    "experiment_names",
    "folder_state",
    "load_experiments",
    "multirun_commands",
    "plan",
    "prepare",
    "run_sweep",
    "select",
]
