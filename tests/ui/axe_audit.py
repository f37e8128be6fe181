"""axe-core audits of what the course renders (WCAG 2.0/2.1 A and AA rules), in a Playwright page.

axe-core is the npm package in the root package.json, installed with ``npm ci`` on first use
as the decks' assets are (`splinelab_course.assets.ensure_npm_packages`), injected into the
page from ``node_modules/axe-core/axe.min.js`` and run on a context (CSS selectors to include
and exclude), so a JupyterLab audit covers the cells' outputs and rendered markdown, not
JupyterLab's own editors and chrome. A violation of impact ``serious`` or ``critical`` fails;
`report` prints each with the nodes it found.
"""

from __future__ import annotations

from splinelab_course import assets

AXE_JS = assets.REPO / "node_modules" / "axe-core" / "axe.min.js"
TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa"]
FAILING = ("serious", "critical")

# the course's content in JupyterLab: every output, and every rendered markdown cell
LAB_CONTENT = [".jp-NotebookPanel:not(.lm-mod-hidden) .jp-OutputArea-output",
               ".jp-NotebookPanel:not(.lm-mod-hidden) .jp-MarkdownCell .jp-RenderedMarkdown"]
# JupyterLab's own MathJax 3 rendering of the math (nine in ten of a lesson's nodes; its
# markup and assistive MathML are JupyterLab's, the decks' math is audited in the decks)
LAB_NOT_CONTENT = ["mjx-container"]

RUN_JS = """
async ([context, tags]) => {
  const r = await axe.run(context, {runOnly: {type: 'tag', values: tags},
                                    resultTypes: ['violations']});
  return r.violations.map(v => ({id: v.id, impact: v.impact, help: v.help, tags: v.tags,
    nodes: v.nodes.map(n => ({target: n.target.join(' '), html: n.html.slice(0, 200),
                              summary: (n.failureSummary || '').slice(0, 300)}))}));
}
"""


def audit(page, include, exclude=()) -> list[dict]:
    """Every axe violation (any impact) in ``include`` minus ``exclude`` (CSS selectors)."""
    if not AXE_JS.exists():
        assets.ensure_npm_packages()
    if not page.evaluate("() => typeof window.axe !== 'undefined'"):
        page.add_script_tag(path=str(AXE_JS))
    context = {"include": [[s] for s in include]}
    if exclude:
        context["exclude"] = [[s] for s in exclude]
    return page.evaluate(RUN_JS, [context, TAGS])


def failing(violations: list[dict]) -> list[dict]:
    return [v for v in violations if v["impact"] in FAILING]


def report(where: str, violations: list[dict]) -> str:
    """One paragraph per violation: rule, impact, help, the first nodes and why."""
    lines = []
    for v in violations:
        lines.append(f"{where}: {v['id']} ({v['impact']}): {v['help']} "
                     f"[{len(v['nodes'])} node(s)]")
        for n in v["nodes"][:5]:
            lines.append(f"    {n['target']}: {n['html']}\n      {n['summary']}")
    return "\n".join(lines)
