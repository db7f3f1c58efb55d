"""The minimal system of docs/ssp.md, copied as a newcomer would (its SystemStructure.ssd and
resources/gm.ssv blocks into a folder next to dist/): `cosim validate` finds no problem, `cosim run`
runs it, `cosim export` makes an .ssp that fmpy (the documented helpers) and libcosimpy run with
the same numbers, and the seed in the .ssv is what all three use (editing it changes the result)."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np

import helpers
import ssp_tools

STOP, H = 1.0, 0.005
N = round(STOP / H)


def _copy_minimal_system(tmp: Path, dist: Path) -> Path:
    text = (helpers.REPO_ROOT / "docs" / "ssp.md").read_text()
    blocks = re.findall(r"^```xml\n(.*?)^```", text, re.S | re.M)
    ssd = next(b for b in blocks if "<ssd:SystemStructureDescription" in b)
    ssv = next(b for b in blocks if "<ssv:ParameterSet" in b)
    assert 'source="resources/gm.ssv"' in ssd and 'name="seed"' in ssv
    (tmp / "dist").symlink_to(dist)
    folder = tmp / "my_system"
    (folder / "resources").mkdir(parents=True)
    (folder / "SystemStructure.ssd").write_text(ssd)
    (folder / "resources" / "gm.ssv").write_text(ssv)
    return folder


def _all_three(folder: Path, work: Path) -> dict[str, np.ndarray]:
    ssp = ssp_tools.export(folder, work / f"{folder.name}.ssp")
    zero, _, _ = ssp_tools.cosim_ssp(ssp, work / "zero.csv", ["sb.x[1]"], "zero", ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    prop, _, _ = ssp_tools.cosim_ssp(ssp, work / "prop.csv", ["sb.x[1]"], "propagate", ["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    fmpy, _ = ssp_tools.fmpy_ssp(ssp, STOP, H)
    lc = ssp_tools.libcosim_ssp_all(ssp, STOP, H, ["sb.x[1]"])
    assert helpers.rel_peak_diff(zero["sb.x[1]"][1:], fmpy["sb.x[1]"][:N]) <= 1e-9
    assert helpers.rel_peak_diff(prop["sb.x[1]"][1:], lc["sb.x[1]"]) <= 1e-6
    return {"zero": zero["sb.x[1]"], "propagate": prop["sb.x[1]"]}


def test_minimal_system_of_the_docs(tmp_path, dist_dir, cosim, record_metric):
    folder = _copy_minimal_system(tmp_path, dist_dir)
    p = helpers.run_cosim(["validate", folder])
    assert "no problems found" in p.stdout, p.stdout
    rows, _, _ = ssp_tools.cosim_ssp(folder, tmp_path / "run.csv", ["sb.x[1]"], extra=["--stop-time", repr(STOP), "--algorithm", "jacobi"])
    assert len(rows) == N + 1 and np.max(np.abs(rows["sb.x[1]"])) > 0
    seed7 = _all_three(folder, tmp_path)
    record_metric("peak |x1| [m], seed 7", float(np.max(np.abs(seed7["zero"]))))
    ssv = folder / "resources" / "gm.ssv"
    ssv.write_text(ssv.read_text().replace('<ssv:Integer value="7"/>', '<ssv:Integer value="8"/>'))
    other = tmp_path / "seed8"
    other.mkdir()
    seed8 = _all_three(folder, other)
    assert not np.array_equal(seed7["zero"], seed8["zero"]), "the seed in the .ssv must reach every tool"
