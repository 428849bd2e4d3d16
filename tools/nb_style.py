"""How far the library notebooks are from nbdev's own style: per notebook, the export cells and their median length,
the share of exports followed by an example with stored output before the next export, and in the exported library
the lines over 100 characters and the statements joined with `;`.
    python tools/nb_style.py [--per-notebook]"""
import ast, io, json, statistics, sys, tokenize
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
LIB_DIRS = ("core", "agents", "run", "analysis", "ops")

def notebook_stats(path: Path) -> dict:
    cells = json.loads(path.read_text())["cells"]
    code = [c for c in cells if c["cell_type"] == "code"]
    src = lambda c: "".join(c["source"])
    is_export = lambda c: src(c).lstrip().startswith("#| export")
    exports = [i for i, c in enumerate(code) if is_export(c)]
    def example_after(i):
        for c in code[i + 1:]:
            if is_export(c): return False
            s = src(c).strip()
            if s.startswith("show_doc(") or s.startswith("#| hide") or s.startswith("#|hide"): continue
            if c.get("outputs"): return True
        return False
    lines = [len(src(code[i]).strip().splitlines()) for i in exports]
    return {"notebook": str(path.relative_to(ROOT / "nbs")), "exports": len(exports),
            "median_lines": statistics.median(lines) if lines else 0,
            "with_example": sum(example_after(i) for i in exports)}

def written_lines(text: str) -> list[str]:
    "A module's lines but nbdev's generated `__all__` (nbdev wraps it at 120 characters, not a setting)."
    out, in_all = [], False
    for l in text.splitlines():
        if l.startswith("__all__ = ["): in_all = True
        if not in_all: out.append(l)
        if in_all and l.rstrip().endswith("]"): in_all = False
    return out

def semicolons(text: str) -> int:
    "Statements joined with `;` (tokens, so not those inside strings)."
    try: return sum(t.type == tokenize.OP and t.string == ";" for t in tokenize.generate_tokens(io.StringIO(text).readline))
    except (tokenize.TokenError, SyntaxError): return 0

def main(per_notebook: bool = False):
    nbs = sorted(p for d in LIB_DIRS for p in (ROOT / "nbs" / d).glob("*.ipynb"))
    rows = [notebook_stats(p) for p in nbs]
    if per_notebook:
        for r in rows: print(f"{r['notebook']:32} exports {r['exports']:3}  median lines {r['median_lines']:5}  followed by an example {r['with_example']:3}")
    ex = sum(r["exports"] for r in rows)
    all_lines = [n for p in nbs for n in [len("".join(c["source"]).strip().splitlines()) for c in json.loads(p.read_text())["cells"]
                 if c["cell_type"] == "code" and "".join(c["source"]).lstrip().startswith("#| export")]]
    lib = [p for p in (ROOT / "euclid_nb").rglob("*.py") if p.name != "_modidx.py"]
    text = {p: p.read_text() for p in lib}
    long = sum(len(l) > 100 for t in text.values() for l in written_lines(t))
    semi = sum(semicolons(t) for t in text.values())
    print(f"library notebooks: {len(nbs)}; export cells: {ex}; median export cell: {statistics.median(all_lines)} lines; "
          f"followed by an example with output: {sum(r['with_example'] for r in rows)} of {ex} "
          f"({100 * sum(r['with_example'] for r in rows) / ex:.0f}%)")
    print(f"library: {len(lib)} modules; lines over 100 characters (nbdev's __all__ aside): {long}; "
          f"statements joined with ';': {semi}")

if __name__ == "__main__": main("--per-notebook" in sys.argv)
