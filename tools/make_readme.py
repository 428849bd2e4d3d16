"""Render README.md from nbs/index.ipynb without quarto.

nbdev's own README renderer needs quarto, which this project cannot install; this script does the same job for the
landing page: markdown cells verbatim, code cells as ```python blocks (cells flagged `#| hide` dropped, `#|` directive
lines removed, `#| echo: false` shows only the output), text outputs as plain blocks, images by their file reference.
`python tools/make_readme.py` writes README.md; `--check` exits 1 if README.md is stale (tests/test_readme.py uses it).
"""
import json, re, sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
HEADER = "<!-- Generated from nbs/index.ipynb by tools/make_readme.py: edit the notebook, not this file. -->\n\n"

def _directives(src):
    return {l[3:].strip().split(":")[0].strip(): l[3:] for l in src.splitlines() if l.startswith("#|")}

def rebase(md: str) -> str:
    "Links relative to nbs/ (the notebook's folder) made relative to the repository root: ../x -> x, core/00_config.ipynb -> nbs/core/00_config.ipynb."
    def one(t: str) -> str:
        if re.match(r"[a-z]+:|#|/", t): return t  # https:, mailto:, an anchor, an absolute path
        return t[3:] if t.startswith("../") else f"nbs/{t}"
    md = re.sub(r"\]\(([^)\s]+)\)", lambda m: f"]({one(m.group(1))})", md)
    return re.sub(r'src="([^"]+)"', lambda m: f'src="{one(m.group(1))}"', md)

def render(nb_path=ROOT / "nbs" / "index.ipynb") -> str:
    "README text for the notebook at `nb_path`."
    nb = json.loads(Path(nb_path).read_text())
    out = []
    for cell in nb["cells"]:
        src = "".join(cell["source"])
        if cell["cell_type"] == "markdown":
            out.append(rebase(src.strip())); continue
        if cell["cell_type"] != "code": continue
        d = _directives(src)
        if "hide" in d or "default_exp" in d: continue
        code = "\n".join(l for l in src.splitlines() if not l.startswith("#|")).strip()
        if "echo" not in d and code: out.append(f"```python\n{code}\n```")
        for o in cell.get("outputs", []):
            if o.get("output_type") == "stream": text = "".join(o["text"])
            elif "data" in o and "text/markdown" in o["data"]:
                out.append(rebase("".join(o["data"]["text/markdown"]).strip())); continue
            elif "data" in o and "text/plain" in o["data"]: text = "".join(o["data"]["text/plain"])
            else: continue
            if text.strip(): out.append(f"```\n{text.rstrip()}\n```")
    return HEADER + "\n\n".join(out) + "\n"

if __name__ == "__main__":
    if bad := [a for a in sys.argv[1:] if a != "--check"]:  # before anything is written
        print(f"make_readme: unknown argument {bad[0]!r}; usage: python tools/make_readme.py [--check]", file=sys.stderr); sys.exit(2)
    txt, readme = render(), ROOT / "README.md"
    if "--check" in sys.argv:
        ok = readme.exists() and readme.read_text() == txt
        print("README.md is current" if ok else "README.md is stale: run `python tools/make_readme.py`")
        sys.exit(0 if ok else 1)
    readme.write_text(txt); print(f"wrote {readme}")
