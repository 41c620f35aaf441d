"""The report: statistics with numbers checked by hand, then figures and tables from fake run folders."""

from __future__ import annotations

import csv
import json
import math
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from fakeruns import write_fake_run, write_fake_sweep
from matplotlib.figure import Figure

from starcraft_rl.report import ReportError, experiment_numbers, figures, report, stats, table2
from starcraft_rl.report.runs import load_runs
from starcraft_rl.run import layout

# ---------------------------------------------------------------- stats, by hand


def test_block_win_ratios_drop_the_incomplete_last_block():
    won = np.array([1, 1, 0, 0, 1, 0, 1])
    assert stats.block_win_ratios(won, block=2).tolist() == [1.0, 0.0, 0.5]


def test_500_game_blocks_of_a_run():
    won = np.r_[np.ones(500), np.zeros(250), np.ones(250), np.zeros(499)]
    assert stats.block_win_ratios(won).tolist() == [1.0, 0.5]


def test_block_size_is_the_papers_500_unless_runs_are_too_short_for_five_points():
    assert stats.block_size(50_000) == 500
    assert stats.block_size(2500) == 500
    assert stats.block_size(2499) == 499
    assert stats.block_size(60) == 12
    assert stats.block_size(3) == 1


def test_mean_band_is_mean_plus_minus_one_standard_error():
    # block 1: 0.2, 0.4 -> mean 0.3, sample std 0.1414, s.e. 0.1414/sqrt(2) = 0.1
    # block 2: 0.4, 0.8 -> mean 0.6, s.e. 0.2
    band = stats.mean_band(np.array([[0.2, 0.4], [0.4, 0.8]]), block=500)
    assert band.games.tolist() == [500, 1000]
    np.testing.assert_allclose(band.mean, [0.3, 0.6])
    np.testing.assert_allclose(band.low, [0.2, 0.4])
    np.testing.assert_allclose(band.high, [0.4, 0.8])
    assert band.n_seeds.tolist() == [2, 2]


def test_mean_band_with_a_shorter_seed_and_a_single_seed():
    blocks = stats.stack_blocks([np.array([0.2, 0.4]), np.array([0.4])])
    assert np.isnan(blocks[1, 1])
    band = stats.mean_band(blocks, block=10)
    np.testing.assert_allclose(band.mean, [0.3, 0.4])
    assert band.n_seeds.tolist() == [2, 1]
    # one seed: no spread to measure, the band is the line
    assert band.low[1] == band.high[1] == 0.4


def test_last_window_win_ratio():
    won = np.r_[np.ones(500), np.zeros(750), np.ones(250)]
    assert stats.last_window_win_ratio(won) == 0.25  # last 1000: 750 lost, 250 won
    assert stats.last_window_win_ratio(np.array([1, 0, 1, 1])) == 0.75  # fewer games: all of them
    assert math.isnan(stats.last_window_win_ratio(np.array([])))


def test_summary_mean_sample_std_and_best():
    s = stats.summarise(np.array([0.6, 0.7, 0.8]))
    assert s.mean == pytest.approx(0.7)
    assert s.std == pytest.approx(0.1)  # sqrt((0.01 + 0 + 0.01) / 2)
    assert s.best == 0.8
    assert s.n == 3
    one = stats.summarise(np.array([0.5]))
    assert one.mean == 0.5 and math.isnan(one.std) and one.best == 0.5
    assert stats.summarise(np.array([])).n == 0


@pytest.mark.parametrize(
    ("df", "t"),
    [
        (1, 12.7062047),
        (2, 4.3026527),
        (4, 2.7764451),
        (10, 2.2281389),
        (30, 2.0422725),
        (math.inf, 1.9599640),
    ],
)
def test_student_t_quantile_matches_the_tables(df, t):
    assert stats.student_t_quantile(0.975, df) == pytest.approx(t, abs=1e-6)
    assert stats.student_t_quantile(0.025, df) == pytest.approx(-t, abs=1e-6)


def test_student_t_cdf_is_symmetric_and_a_half_at_zero():
    assert stats.student_t_cdf(0.0, 3.5) == pytest.approx(0.5)
    assert stats.student_t_cdf(1.3, 3.5) + stats.student_t_cdf(-1.3, 3.5) == pytest.approx(1.0)


def test_welch_interval_by_hand():
    # a = [1, 3], b = [0, 2]: diff 1; s^2 = 2 each, se = sqrt(2/2 + 2/2) = sqrt(2);
    # df = (1 + 1)^2 / (1/1 + 1/1) = 2; t_0.975,2 = 4.302653; half width = 6.084886
    d = stats.welch_difference(np.array([1.0, 3.0]), np.array([0.0, 2.0]))
    assert d.diff == pytest.approx(1.0)
    assert d.df == pytest.approx(2.0)
    assert d.low == pytest.approx(1.0 - 4.302653 * math.sqrt(2), abs=1e-5)
    assert d.high == pytest.approx(1.0 + 4.302653 * math.sqrt(2), abs=1e-5)
    assert not d.excludes_zero


def test_welch_unequal_sizes_and_variances():
    # a = [1, 2, 3]: var 1, /3; b = [4, 5, 6, 7]: var 5/3, /4 -> se^2 = 0.75
    # df = 0.75^2 / ((1/3)^2 / 2 + (5/12)^2 / 3) = 4.9592
    d = stats.welch_difference(np.array([1, 2, 3]), np.array([4, 5, 6, 7]))
    assert d.diff == pytest.approx(-3.5)
    assert d.df == pytest.approx(0.5625 / (1 / 18 + 25 / 432), rel=1e-9)
    half = stats.student_t_quantile(0.975, d.df) * math.sqrt(0.75)
    assert (d.low, d.high) == (pytest.approx(-3.5 - half), pytest.approx(-3.5 + half))
    assert 2.57 < half / math.sqrt(0.75) < 2.58  # t_0.975 between df 5 (2.571) and df 4.9
    assert d.excludes_zero


def test_welch_without_enough_seeds_has_no_interval():
    d = stats.welch_difference(np.array([0.5]), np.array([0.2, 0.4]))
    assert d.diff == pytest.approx(0.2) and math.isnan(d.low) and math.isnan(d.high)
    assert math.isnan(stats.welch_difference(np.array([]), np.array([0.2, 0.4])).diff)


# ---------------------------------------------------------------- reading runs


def test_load_runs_reads_seed_folders_and_ignores_the_rest(tmp_path):
    write_fake_run(tmp_path / "3v3_sarsa" / "seed0", [1, 0, 1])
    write_fake_run(tmp_path / "3v3_sarsa" / "seed1", [0, 0, 1, 1], complete=False)
    (tmp_path / ".submitit").mkdir()
    (tmp_path / "multirun.yaml").write_text("x: 1\n")
    (tmp_path / "3v3_sarsa" / "notaseed").mkdir()
    (tmp_path / "3v3_nfs" / "seed0").mkdir(parents=True)  # started, no games.csv yet
    runs, warnings = load_runs(tmp_path)
    assert list(runs) == ["3v3_sarsa"]
    assert runs["3v3_sarsa"][0].won.tolist() == [1, 0, 1] and runs["3v3_sarsa"][0].complete
    assert runs["3v3_sarsa"][1].n_games == 4 and not runs["3v3_sarsa"][1].complete
    assert warnings == [f"{tmp_path / '3v3_nfs' / 'seed0'}: no games yet (no games.csv), left out"]


def test_load_run_leaves_out_a_half_written_last_line_says_so_and_sorts_games(tmp_path):
    folder = write_fake_run(tmp_path / "x" / "seed0", [1, 0, 1], complete=False)
    text = (folder / "games.csv").read_text().splitlines()
    (folder / "games.csv").write_text("\n".join([text[0], text[3], text[1], text[2], "3,"]) + "\n")
    runs, warnings = load_runs(tmp_path)
    assert runs["x"][0].won.tolist() == [1, 0, 1]
    assert warnings == [
        f"{folder / 'games.csv'}: 1 damaged row left out of 4 (unreadable, out of range, or a game seen twice)"
    ]


def test_damaged_rows_of_every_kind_are_left_out_and_counted(tmp_path):
    folder = write_fake_run(tmp_path / "x" / "seed0", [1, 0, 1, 1, 0], complete=False)
    lines = (folder / "games.csv").read_text().splitlines()
    damaged = [
        "garbage",  # one field
        "7,1,0,900,3,0,1.0,0.5,extra,fields,here",  # too many fields
        "8,2,0,900,3,0,1.0,0.5",  # won is not 0 or 1
        "x,1,0,900,3,0,1.0,0.5",  # game is not a number
        lines[2],  # game 1 a second time
        "9,1",  # cut short, but game and won are there: kept
    ]
    (folder / "games.csv").write_text("\n".join([*lines, *damaged]) + "\n")
    runs, warnings = load_runs(tmp_path)
    assert runs["x"][0].won.tolist() == [1, 0, 1, 1, 0, 1]
    assert len(warnings) == 1 and "5 damaged rows left out of 11" in warnings[0]


def test_runs_are_found_in_any_folder_of_them(tmp_path):
    """A runs root, one experiment's folder, one run; the published layout and the old scrl train one."""
    write_fake_sweep(tmp_path / "results" / "runs", games=10, seeds=2)
    write_fake_run(tmp_path / "old" / "6v6" / "nfs" / "seed1", [1] * 10, "6v6", "nfs", 1)  # before the layout
    write_fake_run(tmp_path / "old" / "6v6" / "nfs" / "seed2", [1] * 10, "6v6", "nfs", 2, init="x/seed2")

    def found(root):
        return [(r.experiment, r.seed) for r in layout.find_runs(root)]

    assert len(found(tmp_path / "results" / "runs")) == 12
    assert found(tmp_path / "results" / "runs" / "3v3_nfs") == [("3v3_nfs", 0), ("3v3_nfs", 1)]
    assert found(tmp_path / "results" / "runs" / "6v6_nfs" / "seed1") == [("6v6_nfs", 1)]
    assert found(tmp_path / "old") == [("6v6_incremental_nfs", 2), ("6v6_nfs", 1)]
    assert found(tmp_path / "results") == []  # a sweep's folder: its runs are one level further


def test_a_run_of_scrl_train_is_found_under_the_name_the_sweep_gives_it(tmp_path):
    assert layout.experiment_of(None, "3v3", "nfs", None) == "3v3_nfs"
    assert layout.experiment_of(None, "6v6", "sarsa", "runs/3v3_sarsa/seed2") == "6v6_incremental_sarsa"
    assert layout.experiment_of("my_variant", "6v6", "sarsa", None) == "my_variant"
    assert layout.run_folder("runs", "3v3_nfs", 4) == Path("runs/3v3_nfs/seed4")


# ---------------------------------------------------------------- tables and figures


def test_paper_table2_is_packaged_with_our_experiment_names():
    paper = table2.paper_table2()
    assert list(paper) == [
        "3v3_sarsa",
        "3v3_nfs",
        "6v6_sarsa",
        "6v6_nfs",
        "6v6_incremental_sarsa",
        "6v6_incremental_nfs",
    ]
    assert (paper["3v3_nfs"].mean, paper["3v3_nfs"].std, paper["3v3_nfs"].best) == (0.75, 0.11, 0.85)
    assert paper["6v6_incremental_sarsa"].incremental and paper["6v6_incremental_sarsa"].label.startswith(
        "6v6"
    )


def test_comparisons_are_welch_differences_beside_the_papers():
    last = {"3v3_nfs": np.array([0.8, 0.9]), "3v3_sarsa": np.array([0.6, 0.7])}
    comps = {(c.a, c.b): c for c in table2.comparisons(last)}
    c = comps[("3v3_nfs", "3v3_sarsa")]
    assert c.ours.diff == pytest.approx(0.2)
    assert c.paper_diff == pytest.approx(0.05)
    # a = [.8, .9], b = [.6, .7]: s^2 = .005 each, se = sqrt(.005), df 2
    assert c.ours.high - c.ours.diff == pytest.approx(4.302653 * math.sqrt(0.005), abs=1e-6)
    assert math.isnan(comps[("6v6_incremental_nfs", "6v6_nfs")].ours.diff)  # neither ran


def test_report_writes_figures_and_tables_from_fake_runs(tmp_path, capsys):
    write_fake_sweep(tmp_path / "runs", games=3000, seeds=3)
    (tmp_path / "sweep.json").write_text(
        json.dumps(
            {
                "sittings": [
                    {
                        "started": "2025-01-01T00:00:00+00:00",
                        "wall_time_s": 1800.0,
                        "runs_trained": 18,
                        "runs_skipped": 0,
                        "runs_failed": [],
                        "workers": 2,
                        "games": 3000,
                        "seeds": 3,
                    }
                ],
                "wall_time_s": 1800.0,
                "machine": {"cpu": "Fake CPU 9000", "cores": 2, "python": "3.11"},
            }
        )
    )
    report(str(tmp_path / "runs"), str(tmp_path))
    for name in ("fig3.png", "fig4.png", "fig5.png", "table2.csv", "table2.md"):
        assert (tmp_path / name).stat().st_size > 0
    rows = list(csv.DictReader((tmp_path / "table2.csv").read_text().splitlines()))
    assert [r["experiment"] for r in rows] == list(table2.paper_table2())
    runs, _ = load_runs(tmp_path / "runs")
    expected = np.mean([r.won[-1000:].mean() for r in runs["3v3_sarsa"].values()])
    assert float(rows[0]["mean"]) == pytest.approx(expected, abs=1e-4)
    assert rows[0]["seeds"] == "3" and rows[0]["games_min"] == "3000" and rows[0]["paper_mean"] == "0.7000"
    assert float(rows[0]["mean_minus_paper"]) == pytest.approx(float(rows[0]["mean"]) - 0.70, abs=2e-4)
    md = (tmp_path / "table2.md").read_text()
    assert "| 3v3 Online Sarsa | 3 | 3000 |" in md
    assert "incremental vs non-incremental 6v6, NFS" in md and "Welch" in md
    assert "30.0 min" in md and "Fake CPU 9000" in md
    out = capsys.readouterr().out
    assert "Table II" in out and "3v3 Online Sarsa" in out


def test_a_missing_experiment_is_reported_not_a_crash(tmp_path, capsys):
    write_fake_sweep(
        tmp_path / "runs", games=1200, seeds=2, skip=("6v6_incremental_nfs", "6v6_incremental_sarsa")
    )
    report(str(tmp_path / "runs"), str(tmp_path / "out"))
    assert (tmp_path / "out" / "fig5.png").exists()
    md = (tmp_path / "out" / "table2.md").read_text()
    assert "Missing (no finished runs yet): `6v6_incremental_sarsa`, `6v6_incremental_nfs`" in md
    assert "| 6v6 Incremental NFS | 0 | \u2013 |" in md
    assert "240-game blocks" in md  # 1200 games: too short for five 500-game blocks
    assert "No `sweep.json`" in md
    assert "missing (no finished runs yet)" in capsys.readouterr().out


def snapshot(folder: Path) -> dict[str, bytes]:
    return {
        str(p.relative_to(folder)): p.read_bytes() for p in sorted(Path(folder).rglob("*")) if p.is_file()
    }


def test_a_report_with_no_finished_runs_writes_nothing(tmp_path):
    (tmp_path / "runs").mkdir()
    with pytest.raises(ReportError, match="no finished runs.*nothing written"):
        report(str(tmp_path / "runs"), str(tmp_path / "out"))
    write_fake_run(tmp_path / "runs" / "3v3_nfs" / "seed0", [1] * 30, complete=False)  # still going
    with pytest.raises(ReportError, match=r"1 run there has not finished yet: 3v3_nfs seed 0 \(30 of \? games\)"):
        report(str(tmp_path / "runs"), str(tmp_path / "out"))
    assert not (tmp_path / "out").exists()
    with pytest.raises(ReportError, match="no such folder"):
        report(str(tmp_path / "nothing"), str(tmp_path / "out"))


def test_a_report_with_no_runs_leaves_the_published_report_as_it_was(tmp_path):
    """The README's bare `scrl report` after `scrl train`, with results/ as the out folder."""
    published = tmp_path / "results"
    write_fake_sweep(published / "runs", games=1200, seeds=2)
    report(str(published / "runs"), str(published))
    before = snapshot(published)
    (tmp_path / "runs").mkdir()
    with pytest.raises(ReportError):
        report(str(tmp_path / "runs"), str(published))
    # other finished runs must not replace the published report either
    write_fake_run(tmp_path / "runs" / "3v3_nfs" / "seed0", [1] * 30)
    with pytest.raises(ReportError, match="holds the report of"):
        report(str(tmp_path / "runs"), str(published))
    assert snapshot(published) == before


@pytest.mark.parametrize("kind", ["empty", "a file", "through a file"])
def test_an_out_that_cannot_be_a_folder_is_refused_before_reading(tmp_path, kind):
    write_fake_run(tmp_path / "runs" / "3v3_nfs" / "seed0", [1] * 30)
    (tmp_path / "f").write_text("x")
    out = {"empty": "", "a file": str(tmp_path / "f"), "through a file": str(tmp_path / "f" / "o")}[kind]
    before = snapshot(tmp_path)
    with pytest.raises(ReportError, match="out="):
        report(str(tmp_path / "runs"), out)
    assert snapshot(tmp_path) == before


def test_a_damaged_games_csv_is_warned_about_and_its_rows_left_out(tmp_path, capsys):
    runs = tmp_path / "runs"
    write_fake_sweep(runs, games=1200, seeds=2)
    csv_path = runs / "3v3_nfs" / "seed1" / "games.csv"
    good = csv_path.read_text()
    report(str(runs), str(tmp_path / "clean"))
    with open(csv_path, "a") as f:
        f.write("1200,7,0,900,3,0,1.0,0.5\nnot,a,row\n12")  # won=7, text, a half-written line
    damaged = snapshot(runs)
    capsys.readouterr()
    report(str(runs), str(tmp_path / "out"))
    err = capsys.readouterr().err
    assert f"warning: {csv_path}: 3 damaged rows left out of 1203" in err.replace("\n", "")
    assert snapshot(runs) == damaged and csv_path.read_text().startswith(good)  # the run is not touched
    # the numbers are those of the run without its damaged rows
    assert (tmp_path / "out" / "table2.csv").read_text() == (tmp_path / "clean" / "table2.csv").read_text()


def test_seeds_with_different_numbers_of_games_are_refused_unless_games_is_named(tmp_path, capsys):
    write_fake_run(tmp_path / "runs" / "3v3_nfs" / "seed0", np.r_[np.zeros(50, int), np.ones(950, int)])
    write_fake_run(tmp_path / "runs" / "3v3_nfs" / "seed1", [1] * 50, seed=1)
    with pytest.raises(ReportError, match=r"^3v3_nfs: .*different numbers of games \(50 and 1000\).*games=<n>"):
        report(str(tmp_path / "runs"), str(tmp_path / "out"))
    assert not (tmp_path / "out").exists()
    with pytest.raises(ReportError, match="games=100: 3v3_nfs seed 1 finished at 50 games"):
        report(str(tmp_path / "runs"), str(tmp_path / "out"), games=100)
    assert not (tmp_path / "out").exists()
    report(str(tmp_path / "runs"), str(tmp_path / "out"), games=50)  # each seed's first 50 games
    rows = csv.DictReader((tmp_path / "out" / "table2.csv").read_text().splitlines())
    row = next(r for r in rows if r["experiment"] == "3v3_nfs")
    assert (row["seeds"], row["games_min"], row["games_max"], row["mean"]) == ("2", "50", "50", "0.5000")
    assert "first 50 games (`games=50`)" in (tmp_path / "out" / "table2.md").read_text()


def test_report_games_key_is_checked():
    from starcraft_rl.config import ReportConfig, UsageError

    ReportConfig(games=None).check()
    ReportConfig(games=7).check()
    for bad in (0, -3, 1.5, True):
        with pytest.raises(UsageError, match="games="):
            ReportConfig(games=bad).check()


def test_unfinished_runs_are_listed_apart_and_left_out_of_table_and_figures(tmp_path, capsys):
    write_fake_sweep(tmp_path / "done" / "runs", games=3000, seeds=2)
    import shutil

    mixed = Path(shutil.copytree(tmp_path / "done", tmp_path / "mixed"))
    # one interrupted seed of 3v3_nfs, 10 games into 40,000, and an experiment with no finished seed
    run = write_fake_run(mixed / "runs" / "3v3_nfs" / "seed2", [0] * 10, algo="nfs", seed=2, complete=False,
                         time_limit=2400)
    ident = json.loads((run / "identity.json").read_text())
    (run / "identity.json").write_text(json.dumps({**ident, "games": 40000}))
    write_fake_run(mixed / "runs" / "6v6_extra" / "seed0", [1] * 7, scenario="6v6", complete=False)
    report(str(tmp_path / "done" / "runs"), str(tmp_path / "done"))
    capsys.readouterr()
    report(str(mixed / "runs"), str(mixed))
    out = capsys.readouterr().out
    # the table, the comparisons, the figures and their 500-game blocks are those of the finished runs
    for name in ("fig3.png", "fig4.png", "fig5.png", "table2.csv"):
        assert (mixed / name).read_bytes() == (tmp_path / "done" / name).read_bytes(), name
    md = (mixed / "table2.md").read_text()
    assert md.replace(md[md.index("## Unfinished runs"):md.index("## The paper's")], "") == (
        tmp_path / "done" / "table2.md"
    ).read_text()
    assert "| `3v3_nfs` | 2 | 10 of 40000 |" in md and "| `6v6_extra` | 0 | 7 of ? |" in md
    assert "finished" not in md.split("## Unfinished runs")[0]  # no "3 (2 finished)" rows
    assert "not finished, left out of Table II and the figures (2)" in out
    assert "3v3_nfs seed 2 (10 of 40000 games)" in out and "6v6_extra seed 0 (7 of ? games)" in out


def test_scrl_report_of_no_runs_is_one_line_exit_2(tmp_path):
    (tmp_path / "runs").mkdir()
    result = subprocess.run(
        [sys.executable, "-m", "starcraft_rl.cli", "report", "runs=runs"],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=False,
        env={**os.environ, "PYTHONPATH": str(Path(__file__).parent.parent)},
    )
    assert result.returncode == 2 and result.stdout == ""
    assert (
        result.stderr.startswith("error: runs='runs': no finished runs")
        and len(result.stderr.splitlines()) == 1
    )
    assert [p.name for p in tmp_path.iterdir()] == ["runs"] and not any((tmp_path / "runs").iterdir())


@pytest.mark.parametrize(
    ("key", "message"),
    [
        ("", "error: 3v3_nfs: its finished seeds played different numbers of games (20 and 30)"),
        ("games=0", "error: games=0: must be an integer in [1, "),
        ("games=25", "error: games=25: 3v3_nfs seed 1 finished at 20 games"),
    ],
)
def test_scrl_report_of_seeds_that_cannot_be_compared_is_one_line_exit_2(tmp_path, key, message):
    write_fake_run(tmp_path / "runs" / "3v3_nfs" / "seed0", [1] * 30)
    write_fake_run(tmp_path / "runs" / "3v3_nfs" / "seed1", [1] * 20, seed=1)
    before = snapshot(tmp_path)
    result = subprocess.run(
        [sys.executable, "-m", "starcraft_rl.cli", "report", "runs=runs", *([key] if key else [])],
        cwd=tmp_path,
        capture_output=True,
        text=True,
        check=False,
        env={**os.environ, "PYTHONPATH": str(Path(__file__).parent.parent)},
    )
    assert result.returncode == 2 and result.stdout == "", result.stderr
    assert result.stderr.startswith(message) and len(result.stderr.splitlines()) == 1, result.stderr
    assert snapshot(tmp_path) == before


@pytest.mark.slow
@pytest.mark.parametrize("published", ["results", "results/builtin"])
def test_the_published_report_is_redrawn_bit_for_bit(published, tmp_path):
    import shutil

    source = Path(__file__).parent.parent / published
    copy = tmp_path / "copy"
    shutil.copytree(
        source, copy, ignore=shutil.ignore_patterns("checkpoints", "replays", "NOTES.md", "grids.png")
    )
    report(str(copy / "runs"), str(copy))
    for name in ("fig3.png", "fig4.png", "fig5.png", "table2.csv", "table2.md"):
        assert (copy / name).read_bytes() == (source / name).read_bytes(), name


def test_experiment_numbers_use_one_block_size_for_all(tmp_path):
    write_fake_run(tmp_path / "a" / "seed0", np.ones(3000, int))
    write_fake_run(tmp_path / "b" / "seed0", np.r_[np.zeros(500, int), np.ones(500, int)])
    bands, last = experiment_numbers(load_runs(tmp_path)[0])
    assert bands["a"].block == bands["b"].block == 200  # 1000 games / 5 points
    assert bands["b"].mean.tolist() == [0, 0, 0.5, 1, 1]
    assert last["b"].tolist() == [0.5]


def test_plot_functions_take_an_ax_and_return_it():
    fig = Figure()
    ax = fig.subplots()
    band = stats.mean_band(np.array([[0.2, 0.4, 0.5], [0.4, 0.6, 0.7]]), block=500)
    assert figures.plot_learning_curve(ax, band, "Online Sarsa", paper_mean=0.7) is ax
    assert ax.get_ylim() == (-0.02, 1.02)
    assert ax.get_xlim()[0] == 0
    assert "500-game block" in ax.get_ylabel()
    labels = [t.get_text() for t in ax.get_legend().get_texts()]
    assert labels == ["68% band (mean \u00b1 s.e.)", "mean of 2 seeds", "paper, Table II: 0.70"]
    assert figures.plot_missing(fig.subplots(), "NFS") is not None


# ---------------------------------------------------------------- draws, trapped seeds, the time limit


def write_drawn_runs(runs: Path) -> None:
    """Three seeds of 3v3_sarsa whose numbers are worked out by hand in the test below.

    1200 games each (seeds of different lengths are not compared). seed0 (time_limit=100 in its
    identity): 200 wins, then 950 draws at 100 frames (timeouts) and 50 losses; seed1 (the default
    2400): 200 losses, 500 wins, 300 draws at 900 frames (both sides emptied, not timeouts), 100 draws
    at 2400 frames (timeouts), 100 losses; seed2: 300 wins, 900 draws at 900 frames.
    """
    won = np.r_[np.ones(200), np.zeros(1000)]
    draw = np.r_[np.zeros(200), np.ones(950), np.zeros(50)]
    frames = np.r_[np.full(200, 50), np.full(950, 100), np.full(50, 40)]
    write_fake_run(runs / "3v3_sarsa" / "seed0", won, draw=draw, frames=frames, time_limit=100)
    won = np.r_[np.zeros(200), np.ones(500), np.zeros(500)]
    draw = np.r_[np.zeros(700), np.ones(400), np.zeros(100)]
    frames = np.r_[np.full(200, 700), np.full(800, 900), np.full(100, 2400), np.full(100, 700)]
    write_fake_run(runs / "3v3_sarsa" / "seed1", won, seed=1, draw=draw, frames=frames)
    won = np.r_[np.ones(300), np.zeros(900)]
    write_fake_run(runs / "3v3_sarsa" / "seed2", won, seed=2, draw=np.r_[np.zeros(200), 1 - won[200:]])


def test_table2_counts_draws_trapped_seeds_and_time_limit_games_by_hand(tmp_path):
    write_drawn_runs(tmp_path / "runs")
    records, _ = load_runs(tmp_path / "runs")
    assert [records["3v3_sarsa"][k].time_limit for k in range(3)] == [100, 2400, 2400]
    report(str(tmp_path / "runs"), str(tmp_path / "out"))
    row = next(csv.DictReader((tmp_path / "out" / "table2.csv").read_text().splitlines()))
    assert row["experiment"] == "3v3_sarsa" and row["mean"] == "0.2000"  # (0 + 0.5 + 0.1) / 3
    # draws over the last 1000: 0.95, 0.40, 0.90 (exactly 0.9 is not over it: one trapped seed);
    # time limit: (950 + 100 + 0) of 3600 games
    assert (row["draw_mean"], row["trapped_seeds"], row["timeout_share"]) == ("0.7500", "1", "0.2917")
    md = (tmp_path / "out" / "table2.md").read_text()
    assert "| -0.30 | 0.75 | 1 | 29.2% |" in md  # best - paper (0.50 - 0.80), then the draw columns
    assert "| 3v3 Online Sarsa | 0 | 1200 | 0.00 | 0.95 (trapped) | 950 (79.2%) |" in md
    assert "| 3v3 Online Sarsa | 1 | 1200 | 0.50 | 0.40 | 100 (8.3%) |" in md
    assert "| 3v3 Online Sarsa | 2 | 1200 | 0.10 | 0.90 | 0 (0.0%) |" in md


def test_trapped_seeds_are_those_over_the_threshold():
    assert stats.TRAPPED_DRAW_RATIO == 0.9
    assert stats.trapped_seeds(np.array([0.95, 0.9, 0.91, np.nan, 0.2])) == 2
    assert stats.trapped_seeds(np.array([0.5, 0.6]), threshold=0.55) == 1


def test_the_time_limit_comes_from_the_runs_identity_or_its_hydra_config(tmp_path):
    from starcraft_rl.report.runs import run_time_limit

    run = write_fake_run(tmp_path / "x" / "seed0", [1, 0], time_limit=300)
    assert run_time_limit(run) == 300
    (run / "identity.json").unlink()
    (run / ".hydra").mkdir()
    (run / ".hydra" / "config.yaml").write_text("scenario: 3v3\ntime_limit: 1200\nseed: 0\n")
    assert run_time_limit(run) == 1200
    (run / ".hydra" / "config.yaml").unlink()
    assert run_time_limit(run) == 2400  # summary.json alone: the default


def test_the_report_of_compressed_runs_equals_that_of_the_same_runs_uncompressed(tmp_path):
    import shutil

    from starcraft_rl.run import publish

    write_fake_sweep(tmp_path / "plain" / "runs", games=1500, seeds=2, skip=("3v3_sarsa",))
    write_drawn_runs(tmp_path / "plain" / "runs")
    packed = Path(shutil.copytree(tmp_path / "plain", tmp_path / "packed"))
    compressed, _ = publish.publish(packed / "runs")
    assert len(compressed) == 13 and not list(packed.rglob("games.csv"))
    report(str(tmp_path / "plain" / "runs"), str(tmp_path / "plain"))
    report(str(packed / "runs"), str(packed))
    for name in ("fig3.png", "fig4.png", "fig5.png", "table2.csv", "table2.md"):
        assert (packed / name).read_bytes() == (tmp_path / "plain" / name).read_bytes(), name


def test_figures_draw_the_draw_ratio_in_a_panel_under_each_learner():
    won = stats.mean_band(np.array([[0.2, 0.4, 0.5], [0.4, 0.6, 0.7]]), block=500)
    drawn = stats.mean_band(np.array([[0.6, 0.2, 0.0], [0.4, 0.2, 0.2]]), block=500)
    spec = figures.FIGURES[0]
    fig = figures.learning_figure(spec, {"3v3_sarsa": won}, {}, None, {"3v3_sarsa": drawn})
    top_left, _, low_left, low_right = fig.axes
    np.testing.assert_allclose(low_left.lines[0].get_ydata(), [0.5, 0.2, 0.1])
    assert low_left.get_ylabel() == "draw ratio" and not low_right.axison  # 3v3_nfs: no runs
    assert top_left.get_ylabel() == "win ratio per 500-game block"
    assert len(figures.learning_figure(spec, {"3v3_sarsa": won}, {}).axes) == 2  # without draws: one row


# ---------------------------------------------------------------- Table II on a terminal


def _printed_rows(text: str) -> list[list[str]]:
    """The cells of each line of a printed rich table."""
    return [[c.strip() for c in line.split("\u2502")[1:-1]] for line in text.splitlines() if "\u2502" in line]


@pytest.mark.parametrize("width", [80, 120])
def test_table2_on_a_terminal_of_80_or_120_columns_cuts_no_cell_short(tmp_path, capsys, monkeypatch, width):
    write_fake_sweep(tmp_path / "runs", games=3000, seeds=2, skip=("6v6_nfs",))
    monkeypatch.setenv("COLUMNS", str(width))
    report(str(tmp_path / "runs"), str(tmp_path / "out"))
    out = capsys.readouterr().out.split("\nwrote ")[0]  # the table and what follows it, not the paths
    assert "\u2026" not in out and max(len(line) for line in out.splitlines()) <= width
    printed = _printed_rows(out)
    csv_rows = list(csv.DictReader((tmp_path / "out" / "table2.csv").read_text().splitlines()))
    for r in csv_rows:
        # the key columns: seeds, mean, std, best, the paper's mean and our mean minus it
        def fmt(x, signed=False):
            return "\u2013" if x == "" else f"{float(x):+.2f}" if signed else f"{float(x):.2f}"

        key = [r["seeds"], fmt(r["mean"]), fmt(r["std"]), fmt(r["best"]), fmt(r["paper_mean"]),
               fmt(r["mean_minus_paper"], True)]
        first_word = r["paper_label"].split()[0]
        lines = [cells for cells in printed if cells and cells[0].startswith(first_word)]
        assert any(all(k in cells for k in key) and cells.index(key[0]) < cells.index(key[-1])
                   for cells in lines), (r["experiment"], key)
    if width >= 120:  # every column
        assert "\u2503 trapped \u2503" in out and "\u2503 draws \u2503" in out


def test_rich_table_takes_the_narrow_layout_only_where_the_wide_one_does_not_fit(tmp_path):
    from rich.console import Console

    write_fake_sweep(tmp_path / "runs", games=1200, seeds=2)
    records, _ = load_runs(tmp_path / "runs")
    _, last = experiment_numbers(records)
    rows = table2.table_rows(last, {n: [r.n_games for r in s.values()] for n, s in records.items()},
                             {n: len(s) for n, s in records.items()},
                             {n: table2.seed_rows(s) for n, s in records.items()})
    headers = {}
    for width in (80, 100, 120, 200):
        console = Console(width=width, record=True)
        console.print(table2.rich_table(rows, width))
        text = console.export_text()
        assert "\u2026" not in text, width
        headers[width] = next(line for line in text.splitlines() if "\u2533" in line).count("\u2533") + 1
    assert headers == {80: 8, 100: 8, 120: 12, 200: 12}  # table2.NARROW_COLUMNS, WIDE_COLUMNS
