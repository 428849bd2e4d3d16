#!/usr/bin/env bash
# Builds the docs website into _site/: a page per notebook in nbs/ (in their numbered order) with the outputs stored
# in them -- tables, figures, the show_doc API entries -- and docs/about.md.
#
# Builder: MkDocs + Material for MkDocs + mkdocs-jupyter (config: mkdocs.yml; pinned in pyproject.toml's `docs`
# extra). Why: nbdev's usual renderer, Quarto, cannot be installed here (quarto-cli's pip package downloads a binary,
# and there is no Debian package); mkdocs-jupyter is pure Python from PyPI, reads .ipynb through nbconvert (already a
# dev dependency), renders stored outputs without a kernel and installs in seconds. Sphinx + myst-nb would also
# work, with a larger install and a Sphinx project to keep.
#
# Nothing is executed: pages show what each notebook stored (`nbdev-test --save`). Offline once installed: MathJax
# comes from the jupyter-server-mathjax wheel (copied into _site/assets/mathjax), fonts are the system's, search is
# local. The notebooks are staged in _site_src/ (cells flagged `#| hide` dropped, `#|` lines removed, `#| echo:
# false` shows only the output, ../figures/ links pointed at the site's figures/), named as nbdev names pages
# (01_envs -> envs.html), each with a markdown twin (envs.html.md), the form nbdev's llms.txt links to once the site is published.
#
# Usage: bash tools/docs.sh    then open _site/index.html (no server needed).
set -euo pipefail
cd "$(dirname "$0")/.."
[ -x .venv/bin/python ] && . .venv/bin/activate
start=$(date +%s)
export NO_MKDOCS_2_WARNING=1  # Material prints a banner about its successor on every build
if ! python -c "import mkdocs_jupyter, material, jupyter_server_mathjax" 2>/dev/null; then
  # the `docs` extra's pins alone (no reinstall of the package); Python 3.10 has no tomllib: the extra via pip
  pins=$(python -c 'import tomllib; print(" ".join(tomllib.load(open("pyproject.toml", "rb"))["project"]["optional-dependencies"]["docs"]))' 2>/dev/null) \
    && pip install -q $pins || pip install -q -e ".[docs]"
  echo "docs: installed the docs extra in $(( $(date +%s) - start )) s"
fi
python - <<'PY'
import json, re, shutil, subprocess, sys
from pathlib import Path
import jupyter_server_mathjax

ROOT = Path.cwd()
NBS, SRC, SITE = ROOT / "nbs", ROOT / "_site_src", ROOT / "_site"
DOCS = SRC / "docs"
shutil.rmtree(DOCS, ignore_errors=True); DOCS.mkdir(parents=True)  # SRC/cache: mkdocs-jupyter's cache

def page_name(nb: Path) -> str:
    "nbdev's page name: the numeric prefix dropped (nbdev.config.nbpath2html)."
    return re.sub(r"^\d+[a-zA-Z0-9]*_", "", nb.stem.lower())

def directives(src: str) -> dict:
    "The `#| key: value` / `#| key value` lines of a cell: {key: value}."
    return {m.group(1): m.group(2).strip() for l in src.splitlines() if (m := re.match(r"#\|\s*([\w-]+):?(.*)", l))}

NOTEBOOKS = sorted(NBS.rglob("*.ipynb"), key=lambda p: p.name)  # the library's chapters sit in nbs/<subpackage>/; one order
BY_STEM = {p.stem: p for p in NOTEBOOKS}

def linked(nb: Path, target: str) -> Path | None:
    "The notebook that a link `target` (relative to `nb`'s folder, without .ipynb) names, if it exists."
    p = (nb.parent / f"{target}.ipynb").resolve()
    return p if p.exists() else None

def stage(nb: Path) -> tuple[dict, str]:
    "The notebook as the site shows it, and its title (first `# ` heading)."
    d = json.loads(nb.read_text())
    up = "../" * len(nb.relative_to(NBS).parts)  # from the notebook's folder to the repository root
    cells, title = [], page_name(nb)
    for c in d["cells"]:
        src = "".join(c["source"])
        c["metadata"] = {k: v for k, v in c.get("metadata", {}).items() if k == "tags"}  # not yet nbdev-cleaned ones too
        if c["cell_type"] == "markdown":
            m = re.match(r"#\s+(.+)", src)
            if m and title == page_name(nb): title = m.group(1).strip()
            src = src.replace(f"]({up}figures/", "](figures/").replace(f'src="{up}figures/', 'src="figures/')  # the site is flat
            # a link to another notebook (`[the study](30_walker_cpubench.ipynb#rq4)`, right in Jupyter and on GitHub)
            # goes to that notebook's page
            src = re.sub(r"\]\(((?:\.\./|\w+/)*\d+[a-z]?_\w+)\.ipynb(#[^)\s]*)?\)",
                         lambda m: f"]({page_name(linked(nb, m.group(1)))}.html{m.group(2) or ''})"
                         if linked(nb, m.group(1)) else m.group(0), src)
            parts = src.split("```")  # outside code fences, a notebook named in code (`06_diversity`) links to its page
            parts[::2] = [re.sub(r"(?<![\[\w])`(\d+[a-z]?_\w+)`(?!\]|\()",
                                 lambda m: f"[`{m.group(1)}`]({page_name(BY_STEM[m.group(1)])}.html)"
                                 if m.group(1) in BY_STEM else m.group(0), t) for t in parts[::2]]
            c["source"] = "```".join(parts)
        elif c["cell_type"] == "code":
            f = directives(src)
            if "hide" in f or "default_exp" in f or f.get("include") == "false": continue
            c["source"] = "\n".join(l for l in src.splitlines() if not l.startswith("#|")).strip("\n")
            # `#| echo: false`, and show_doc cells (nbdev's pages show their output, the API entry, only)
            if f.get("echo") == "false" or re.fullmatch(r"(\s*show_doc\(.*\)\s*)+", c["source"]):
                c["metadata"].setdefault("tags", []).append("hide_input")
            if f.get("output") == "false": c["outputs"] = []
            for o in c.get("outputs", []):  # show_doc's `[source](url){target=...}` is Pandoc's syntax: as HTML
                md = o.get("data", {}).get("text/markdown")
                if md: o["data"]["text/markdown"] = re.sub(r'\[([^\]]+)\]\(([^)\s]+)\)\{([^}]*)\}',
                                                           r'<a href="\2" \3>\1</a>', "".join(md))
        cells.append(c)
    d["cells"] = cells
    d.setdefault("metadata", {}).setdefault("kernelspec", {"name": "python3", "display_name": "Python 3",
                                                           "language": "python"})
    d["metadata"].setdefault("language_info", {"name": "python"})
    return d, title

def as_markdown(d: dict) -> str:
    "The markdown twin of a staged notebook: markdown cells, code in fences, text outputs (figures named only)."
    out = []
    for c in d["cells"]:
        if c["cell_type"] == "markdown": out.append(c["source"].strip()); continue
        if c["cell_type"] != "code": continue
        if c["source"].strip() and "hide_input" not in c.get("metadata", {}).get("tags", []):
            out.append(f"```python\n{c['source'].strip()}\n```")
        for o in c.get("outputs", []):
            data = o.get("data", {})
            if "text/markdown" in data: out.append("".join(data["text/markdown"]).strip())
            elif any(k.startswith("image/") for k in data): out.append("*(figure: see the page)*")
            elif "text/plain" in data or "text" in o:
                out.append("```\n" + "".join(data.get("text/plain", o.get("text", ""))).rstrip() + "\n```")
            elif o.get("output_type") == "error": out.append(f"```\n{o.get('ename')}: {o.get('evalue')}\n```")
    return "\n\n".join(x for x in out if x) + "\n"

pages = {"index": None}
SECTIONS = {"core": "The method (core)", "agents": "Agents", "run": "Runs", "analysis": "Analysis", "ops": "Operations (ops)"}
nav = {"Guide": [], **{v: [] for v in SECTIONS.values()}, "Experiments": []}  # the nav shows the package's layers
twins = {}
assert len({page_name(nb) for nb in NOTEBOOKS}) == len(NOTEBOOKS), "two notebooks would make one page"
for nb in NOTEBOOKS:
    d, title = stage(nb)
    name = page_name(nb)
    if name == "index":
        d["cells"].append({"cell_type": "markdown", "metadata": {}, "source":
            "## This site\n\nEach notebook in `nbs/` is a page, shown with the outputs it stored; the API of each module "
            "is in its notebook's `show_doc` cells. Built by `bash tools/docs.sh` with MkDocs + Material + "
            "mkdocs-jupyter, a pure-Python builder (Quarto, nbdev's own, cannot be installed here): see "
            "[About these docs](about.html)."})  # a notebook's links are not rewritten: the page's name
    (DOCS / f"{name}.ipynb").write_text(json.dumps(d, indent=1))
    twins[name] = as_markdown(d)
    num = re.match(r"^(\d+[a-z]?)_", nb.name)
    if name == "index": continue
    title = re.sub(r"^(Experiment|Appendix|Diagnostics): ", "", re.sub(r"[`*]", "", title))  # its nav section says so
    label = f"{num.group(1)} {title[0].upper()}{title[1:]}" if num else title
    sub = nb.relative_to(NBS).parts[:-1]
    section = SECTIONS[sub[0]] if sub else "Experiments" if num and int(re.match(r"\d+", num.group(1))[0]) >= 20 else "Guide"  # 20 on: experiments
    nav[section].append({label: f"{name}.ipynb"})
for f in ("about.md", "extra.css"): shutil.copy(ROOT / "docs" / f, DOCS / f)
shutil.rmtree(SRC / "overrides", ignore_errors=True); shutil.copytree(ROOT / "docs" / "overrides", SRC / "overrides")
if (NBS / "llms.txt").exists(): shutil.copy(NBS / "llms.txt", DOCS / "llms.txt")
(DOCS / "figures").mkdir()
for f in (ROOT / "figures").iterdir():
    if f.suffix.lower() in (".png", ".jpg", ".jpeg", ".gif", ".svg", ".mp4", ".webm"): shutil.copy(f, DOCS / "figures")
cfg = {"INHERIT": "../mkdocs.yml", "docs_dir": "docs", "site_dir": "../_site", "theme": {"custom_dir": "overrides"},
       "nav": [{"Home": "index.ipynb"}, *({k: v} for k, v in nav.items() if v), {"About these docs": "about.md"}]}
(SRC / "mkdocs.yml").write_text(json.dumps(cfg, indent=1))  # JSON is YAML
subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict", "-q", "-f", str(SRC / "mkdocs.yml")], check=True)
for name, md in twins.items(): (SITE / f"{name}.html.md").write_text(md)
def fix_toc(html: str) -> str:
    """mkdocs-jupyter's table of contents slugs a heading without its inline code (`Which agent: `AGENTS``: #which-agent,
    a `make_env` heading: #_1, labelled ''), nbconvert's heading ids keep it (#which-agent-agents): point each such
    link, and "Skip to content", at the heading it names (matched in order by its text without code), labelled with
    the heading's whole text."""
    text = lambda h: " ".join(re.sub(r"<[^>]+>", "", re.sub(r'<a class="anchor-link".*?</a>', "", h)).split())
    heads = [(m.group(2), text(re.sub(r"<code>.*?</code>", "", m.group(3))), text(m.group(3)))
             for m in re.finditer(r'<h([1-6]) id="([^"]*)"[^>]*>(.*?)</h\1>', html, flags=re.S)]
    ids, at = {h[0] for h in heads}, [0]
    def link(m):
        href, label = m.group(2), " ".join(m.group(4).split())
        if href in ids:
            at[0] = next(i + 1 for i, h in enumerate(heads) if h[0] == href); return m.group(0)  # (the TOC is twice)
        i = next((i for i in range(at[0], len(heads)) if heads[i][1] == label), None)
        if i is None: return m.group(0)  # left for the link check below to report
        at[0] = i + 1
        return f'{m.group(1)}#{heads[i][0]}{m.group(3)}{heads[i][2]}{m.group(5)}'
    html = re.sub(r'(<a href=")#([^"]*)(" class="md-nav__link">\s*<span class="md-ellipsis">)(.*?)(</span>)', link, html,
                  flags=re.S)
    h1 = next((h[0] for h in heads), None)
    return re.sub(r'<a href="#[^"]*" class="md-skip">', f'<a href="#{h1}" class="md-skip">', html) if h1 else html

# mkdocs-jupyter inlines JupyterLab's stylesheet (~0.6 MB) in every page: keep one copy, linked from each page
css = {}
for page in SITE.glob("*.html"):
    html = page.read_text()
    def extract(m):
        if len(m.group(1)) < 50_000: return m.group(0)
        fn = css.setdefault(m.group(1), f"assets/stylesheets/jupyter-{len(css)}.css")
        return f'<link rel="stylesheet" href="{fn}">'
    html = re.sub(r'<style type="text/css">(.*?)</style>', extract, html, flags=re.S)
    page.write_text(fix_toc(html) if page.name != "404.html" else html)
for text, fn in css.items(): (SITE / fn).write_text(text)
shutil.copytree(Path(jupyter_server_mathjax.__file__).parent / "static", SITE / "assets" / "mathjax",
                ignore=shutil.ignore_patterns("*.py", "localization"))
# the wheel ships only the STIX-Web fonts, not MathJax's default TeX ones: say so (else e.g. a prime in a subscript
# is a "Math Processing Error"); mkdocs.yml's custom_mathjax_url loads this file after the combined config
(SITE / "assets" / "mathjax" / "config" / "euclid.js").write_text(
    'MathJax.Hub.Config({"HTML-CSS": {availableFonts: [], preferredFont: null, webFont: "STIX-Web", imageFont: null}});\n'
    'MathJax.Ajax.loadComplete("[MathJax]/config/euclid.js");\n')
# link check: every relative href/src of a page (404.html's are absolute, for a server) names a file of the site,
# and every #fragment a heading or element of the page it points at
from html import unescape
from urllib.parse import urlsplit, unquote
pages = sorted(p for p in SITE.glob("*.html") if p.name != "404.html")
page_ids = {p.name: set(re.findall(r'\sid="([^"]+)"', p.read_text())) for p in pages}
links, broken = 0, []
for page in pages:
    for url in re.findall(r'<(?:a|img|link|script|source|video)\b[^>]*?\s(?:href|src)="([^"]*)"', page.read_text()):
        u = urlsplit(unescape(url))
        if u.scheme or u.netloc or not (u.path or u.fragment): continue
        links += 1
        target = (page.parent / unquote(u.path)) if u.path else page
        if not target.exists(): broken.append(f"{page.name}: {url}")
        elif u.fragment and target.suffix == ".html" and u.fragment not in page_ids.get(target.name, ()):
            broken.append(f"{page.name}: {url} (no such anchor)")
print(f"docs: {len(pages) + 1} pages in {SITE.relative_to(ROOT)}/ (open {SITE.relative_to(ROOT)}/index.html); "
      f"{links} relative links, {len(broken)} broken")
if broken: sys.exit("docs: broken links:\n  " + "\n  ".join(broken))
PY
echo "docs: built in $(( $(date +%s) - start )) s"
