"Every relative link in the notebooks' markdown and in the READMEs names a file of the repository; every show_doc renders."
import json, re
from pathlib import Path
import pytest

ROOT = Path(__file__).resolve().parents[1]
LINK = re.compile(r"\]\(([^)\s]+)\)|src=\"([^\"]+)\"")

def relative_links(md: str):
    "The relative link targets of markdown `md`, outside code fences, without their #anchor."
    for m in LINK.finditer("".join(md.split("```")[::2])):
        url = m.group(1) or m.group(2)
        if re.match(r"[a-z]+:|#", url): continue  # https:, mailto:, an anchor of the same page
        yield url.split("#")[0]

def sources():
    for nb in sorted((ROOT / "nbs").rglob("*.ipynb")):
        md = "\n".join("".join(c["source"]) for c in json.loads(nb.read_text())["cells"] if c["cell_type"] == "markdown")
        yield nb.relative_to(ROOT), nb.parent, md
    for readme in (ROOT / "README.md", ROOT / "experiments" / "README.md"):
        yield readme.relative_to(ROOT), readme.parent, readme.read_text()

def test_relative_links_name_files_that_exist():
    "A notebook links another as `NN_name.ipynb` (right in Jupyter; tools/docs.sh maps it to the page)."
    broken = [f"{where}: {url}" for where, base, md in sources() for url in relative_links(md) if not (base / url).exists()]
    assert not broken, "broken relative links:\n" + "\n".join(broken)

def test_relative_links_finds_links_outside_code_only():
    md = "see [a](30_x.ipynb#rq4), [b](https://x.org), [c](#top), <img src=\"../figures/f.png\">\n```\n[d](gone.md)\n```"
    assert list(relative_links(md)) == ["30_x.ipynb", "../figures/f.png"]

def test_each_show_doc_has_a_cell_of_its_own():
    "A cell shows only its last expression: a second `show_doc` in the same cell never renders in the docs."
    crowded = [f"{nb.name} cell {i}: {names}" for nb in sorted((ROOT / "nbs").rglob("*.ipynb"))
               for i, c in enumerate(json.loads(nb.read_text())["cells"]) if c["cell_type"] == "code"
               if len(names := [l for l in "".join(c["source"]).splitlines() if l.startswith("show_doc(")]) > 1]
    assert not crowded, "one show_doc per cell (only the last one renders):\n" + "\n".join(crowded)
