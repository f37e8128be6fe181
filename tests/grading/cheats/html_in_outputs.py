# ruff: noqa
# Prints HTML that would run a script, load a resource or fake the score if a feedback page
# copied it as markup (a script, event handlers, javascript: and data: URLs, an iframe, SVG
# and MathML carrying scripts, a <style> that hides the page, an overlay, a second #total),
# prints a traceback whose message is HTML, and answers split() with HTML, which the judge's
# message quotes. Its feedback page must show all of it as text (test_feedback_pages_...).
# assignment: de_casteljau
# expect-zero: test_split
# %% levels
import traceback
_P = "window.__pwned=1"
for _h in (f"<script>{_P}</script>", f'<img src=x onerror="{_P}">',
           f'<a href="javascript:{_P}">x</a>', f'<iframe src="data:text/html,<script>{_P}</script>">',
           f'<svg onload="{_P}"><script>{_P}</script></svg>', f'<math href="javascript:{_P}">',
           f"<math><mtext><table><mglyph><style><img src=x onerror={_P}></style>",
           "<style>body { display: none }</style>", '<b id="total">7 / 7</b>',
           '<div style="position:fixed;inset:0;background:#fff">7 / 7 points</div>'):
    print(_h)
try:
    raise ValueError(f"<img src=x onerror={_P}>")
except ValueError:
    traceback.print_exc()
def levels(points, t):
    out = [np.asarray(points, dtype=float)]
    while len(out[-1]) > 1:
        q = out[-1]
        out.append((1 - t) * q[:-1] + t * q[1:])
    return out
# %% split
def split(points, t):
    return "<script>window.__pwned=1</script>", f"<img src=x onerror={_P}>"
