"""bezlab.compare on hand-built rows: seed means and spreads, deltas against the parent that
are significant only beyond the seed spread, and the verdict of each kind of claim."""

from __future__ import annotations

import pytest

from bezlab.compare import comparison_table, experiments, parse_claim, pooled_spread, verdict


def row(name, velocity, parent=None, claim="", status="ok", seed=0):
    return {"name": name, "experiment": f"{name} seed={seed}", "change": "", "note": "", "parent": parent,
            "claim": claim, "status": status, "metrics": {"kick_velocity_m_s": velocity, "fell_of_10": 1}}


ROWS = [
    row("base", 1.0), row("base", 1.2, seed=1),                           # mean 1.1, spread 0.2
    row("faster", 1.6, "base", "kick_velocity_m_s higher"),               # +0.5 > 0.2: agrees
    row("wrong", 1.6, "base", "kick_velocity_m_s lower"),                 # the other way: disagrees
    row("close", 1.2, "base", "kick_velocity_m_s higher"),                # +0.1 < 0.2: not significant
    row("orphan", 1.0, "missing", "kick_velocity_m_s higher"),
    row("dead", 0.0, "base", "kick_velocity_m_s higher", status="failed: boom"),
    row("best", 2.0, "base", "kick_velocity_m_s highest"),
]


def test_seed_mean_spread_and_pooled_spread():
    exps = experiments(ROWS)
    assert exps["base"]["mean"]["kick_velocity_m_s"] == pytest.approx(1.1)
    assert exps["base"]["spread"]["kick_velocity_m_s"] == pytest.approx(0.2)
    assert "kick_velocity_m_s" not in exps["faster"]["spread"]  # one seed: borrows the pooled spread
    assert pooled_spread(exps) == {"kick_velocity_m_s": pytest.approx(0.2), "fell_of_10": 0}


@pytest.mark.parametrize("name, expected", [
    ("faster", "agrees"), ("wrong", "disagrees"), ("close", "not significant (the stated direction)"),
    ("orphan", "not comparable: no finished run of missing"), ("dead", "not comparable: no finished run"),
    ("best", "agrees"), ("base", "not comparable: no claim")])
def test_verdicts(name, expected):
    exps = experiments(ROWS)
    assert verdict(exps[name], exps, pooled_spread(exps)) == expected


def test_no_spread_means_nothing_is_significant():
    rows = [row("base", 1.0), row("faster", 5.0, "base", "kick_velocity_m_s higher")]
    exps = experiments(rows)
    assert verdict(exps["faster"], exps, pooled_spread(exps)) == "not significant (the stated direction)"


def test_against_another_sweep_compares_the_same_experiment():
    other = [row("faster", 1.0), row("faster", 1.1, seed=1)]
    exps, ref = experiments(ROWS), experiments(other)
    assert verdict(exps["faster"], exps, pooled_spread({**exps, **ref}), ref) == "agrees"  # 1.6 vs 1.05
    table = comparison_table(ROWS, "kick", other)
    line = next(ln for ln in table.splitlines() if ln.startswith("| faster |"))
    assert "+0.55" in line and line.rstrip(" |").endswith("agrees")


def test_the_table_marks_deltas_within_the_spread():
    table = comparison_table(ROWS, "kick")
    close = next(ln for ln in table.splitlines() if ln.startswith("| close |"))
    assert "+0.1 ~" in close and "not significant" in close


def test_a_bad_claim_names_the_allowed_words():
    with pytest.raises(ValueError, match="higher\\|lower\\|highest\\|lowest"):
        parse_claim("kick_velocity_m_s faster")


def test_key_metrics_match_counts_of_any_number_of_attempts():
    from bezlab.compare import key_metrics

    names = {"kick_velocity_m_s", "accuracy_of_20", "fell_of_20", "pitch_deg", "ball_travel_m", "fell_of_x"}
    assert key_metrics("kick", names) == ["kick_velocity_m_s", "accuracy_of_20", "fell_of_20", "pitch_deg"]
    assert key_metrics("walk", {"fell_of_10", "velocity_random_m_s"}) == ["velocity_random_m_s", "fell_of_10"]
    assert key_metrics("jump", names) == []
