"""docs/interface-contract.md against the hand-written model descriptions.

The contract page lists every variable family of every FMU once (`a[i]`, i = 1…20 for
`a[1]` … `a[20]`) with its causality, type, unit and default. The FMU crates' contract tests
hold each `model-descriptions/<id>.xml` against the code; this test holds the page against
the XMLs, both ways, so the page cannot drift from what the FMUs declare."""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET

import pytest

import helpers

DOC = helpers.REPO_ROOT / "docs" / "interface-contract.md"
FMUS = ["mr_damper", "building", "shear_building", "ground_motion", "controller", "identifier", "modal_identifier"]
INDEX = re.compile(r"^(.*?)\[(\d+)\](.*)$")


def xml_families(model: str) -> dict[str, dict]:
    """Variable families of one model description: name with `[i]`/`[j]` -> causality, type,
    unit, the index range and the set of start values."""
    root = ET.parse(helpers.REPO_ROOT / "model-descriptions" / f"{model}.xml").getroot()
    fam: dict[str, dict] = {}
    for sv in root.find("ModelVariables"):
        name = sv.get("name")
        m = INDEX.match(name)
        base = f"{m.group(1)}[{'j' if m.group(3) else 'i'}]{m.group(3)}" if m else name
        t = sv[0]
        e = fam.setdefault(
            base,
            {"causality": sv.get("causality", "local"), "type": t.tag, "unit": t.get("unit") or "", "idx": [], "start": []},
        )
        assert (e["causality"], e["type"], e["unit"]) == (sv.get("causality", "local"), t.tag, t.get("unit") or ""), (
            f"{model}.xml: the members of {base} differ in causality, type or unit"
        )
        if m:
            e["idx"].append(int(m.group(2)))
        e["start"].append(t.get("start"))
    return fam


def doc_tables() -> dict[str, dict[str, list[str]]]:
    """model -> family name -> the row's cells, from the section `## \\`model\\` — …`."""
    text = DOC.read_text()
    out: dict[str, dict[str, list[str]]] = {}
    model = None
    for line in text.splitlines():
        h = re.match(r"^## `(\w+)`", line)
        if h:
            model = h.group(1)
            out.setdefault(model, {})
            continue
        if line.startswith("## "):
            model = None
        if model is None or not line.startswith("| `"):
            continue
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line.strip())[1:-1]]
        name = re.match(r"^`([^`]+)`", cells[0]).group(1)
        assert name not in out[model], f"{model}: {name} is listed twice"
        out[model][name] = cells
    return out


def number(s: str) -> float | str:
    try:
        return float(s)
    except ValueError:
        return s


@pytest.mark.parametrize("model", FMUS)
def test_contract_page_lists_exactly_the_variables_of_the_model_description(model):
    assert DOC.is_file(), f"{DOC} is missing"
    tables = doc_tables()
    assert model in tables, f"docs/interface-contract.md has no section for `{model}`"
    doc, xml = tables[model], xml_families(model)
    assert sorted(doc) == sorted(xml), (
        f"{model}: only in the page {sorted(set(doc) - set(xml))}, only in the XML {sorted(set(xml) - set(doc))}"
    )
    for name, e in xml.items():
        cells = doc[name]
        assert len(cells) == 6, f"{model}.{name}: expected 6 cells, got {cells}"
        _, causality, typ, unit, default, _ = cells
        assert (causality, typ, unit) == (e["causality"], e["type"], e["unit"]), (
            f"{model}.{name}: page says {(causality, typ, unit)}, XML {(e['causality'], e['type'], e['unit'])}"
        )
        if e["idx"]:
            letter = "j" if "[j]" in name else "i"
            want = f"{letter} = {min(e['idx'])}…{max(e['idx'])}"
            assert want in cells[0], f"{model}.{name}: the page should give the range {want}"
            assert sorted(e["idx"]) == list(range(min(e["idx"]), max(e["idx"]) + 1)), f"{model}.{name}: gaps"
        starts = {s for s in e["start"] if s is not None}
        if len(starts) == 1:
            (s,) = starts
            shown = default.strip("`")
            assert number(shown) == number(s) or (s == "" and shown == ""), (
                f"{model}.{name}: page default {default!r}, XML start {s!r}"
            )
        elif not starts:
            assert default == "", f"{model}.{name}: the XML has no start, the page says {default!r}"


def test_contract_page_documents_per_floor_defaults_that_differ():
    """The two families whose start values differ per floor are spelled out on the page."""
    cells = doc_tables()["controller"]
    n_dev = [s for s in xml_families("controller")["n_dev[i]"]["start"]]
    assert cells["n_dev[i]"][4] == ",".join(n_dev)
    sensors = xml_families("controller")["sensor[i]"]["start"]
    on = [i + 1 for i, s in enumerate(sensors) if s == "true"]
    assert on == list(range(2, 21, 2)) and "2, 4, …, 20" in cells["sensor[i]"][4]
