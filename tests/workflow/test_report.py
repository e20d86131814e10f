"""The replication report's content: every claim and every figure exactly once, findings first."""

import re

import pytest

from bindercontact.replication import claims, report

STAGES = {"kernel": "k", "hfunc": "h", "bounds": "b", "normal": "n", "tangential": "t", "compare": "c",
          "adequacy": "a", "layer": "l", "law": "w", "fastlaw": "f", "dvorkin": "d", "rotation": "r", "dem": "m"}


@pytest.fixture(scope="module")
def records(tiny_run):
    return claims.read_claims(sorted((tiny_run / "results/claims").glob("claims_*.json")))


def figures(claim_ids):
    return {"fig_x": {"stage": "normal", "claims": claim_ids, "path": "x.png", "caption": "Made by ``fig_x``."},
            "fig_y": {"stage": "compare", "claims": [], "path": "y.png", "caption": "no claims"}}


def test_every_claim_and_figure_appears_once(records):
    ctx = report.context(records, figures(["Fig4-agreement"]), STAGES, lambda p: p, lambda p: p)
    shown = [c["id"] for s in ctx["sections"] for g in s["groups"] for c in g["claims"]]
    assert sorted(shown) == sorted(r["id"] for r in records)
    figs = [g["figure"]["name"] for s in ctx["sections"] for g in s["groups"] if g["figure"]]
    assert figs == ["fig_x", "fig_y"]
    normal = next(s for s in ctx["sections"] if s["stage"] == "normal")
    assert normal["groups"][0]["figure"]["name"] == "fig_x"
    assert [c["id"] for c in normal["groups"][0]["claims"]] == ["Fig4-agreement"]  # beside its figure


def test_findings_cite_judged_claims_with_their_numbers(records):
    ctx = report.context(records, figures([]), STAGES, lambda p: p, lambda p: p)
    assert len(ctx["findings"]) >= 5
    by_id = {r["id"]: r for r in records}
    for finding in ctx["findings"]:
        for c in finding["claims"]:
            assert c["verdict"] == by_id[c["id"]]["verdict"]
            assert re.search(r"\d", c["headline"]["value"]), c["id"]  # a number from the claims file
    assert sum(ctx["summary"].values()) == ctx["total"] == len(records)


def test_html_renders_badges_anchors_and_escapes(records):
    html = report.to_html(report.context(records, figures([]), STAGES, lambda p: p, lambda p: p))
    assert html.index('id="findings"') < html.index('id="stage-kernel"')
    assert html.index('id="summary"') < html.index('id="stage-kernel"')
    for r in records:
        assert f'id="{report.anchor(r["id"])}"' in html
    assert '<span class="badge not-reproduced">' in html
    assert "<code>fig_x</code>" in html  # caption literals


def test_headline_names_its_entry():
    rec = {"id": "eq31-upper-bound", "measured": {"integral": 0.25, "paper": 0.5}}
    assert report.headline(rec) == {"label": "integral", "value": "0.25"}
    # a run that measured other entries shows the first one, with its key
    assert report.headline({"id": "eq31-upper-bound", "measured": {"other": 1.0}}) == {"label": "other", "value": "1"}


def test_unknown_stage_or_claim_is_refused(records):
    with pytest.raises(ValueError, match="have no title"):
        report.context(records, {}, {"kernel": "k"}, str, str)
    with pytest.raises(ValueError, match="cite claims not judged"):
        report.context(records, figures(["no-such-claim"]), STAGES, str, str)
