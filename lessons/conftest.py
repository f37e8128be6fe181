"""pytest plugin for the lessons (``pytest --nbval-lax lessons``): no cell may write to stderr,
and every picture a cell shows has a text alternative.

nbval in lax mode checks that every cell runs; a lesson must also run quietly, since a
warning or any other stderr text is what a student (and a deck) would show. After each
notebook cell runs, its outputs are read and any stderr stream fails the cell, and so does
a picture (``image/*`` output) without an ``<img alt>`` that is not empty in its HTML, the
form JupyterLab and the decks show (splinelab.figures).

Explorers show what the lesson text describes: after each cell the kernel is asked for the
state of every displayed explorer (``splinelab.widgets.transport.explorer_states``: its readout,
controls and frame) without running a cell. A hidden check cell (tag ``check``) must leave
every explorer as it found it (``Explorer.restoring``), every explorer's last frame sent must
be its current figure, and an explorer no visible cell drives must still be in the state it
was built in, at the end of the notebook and after every cell before it.
"""

import ast
import re

import pytest

ALT = re.compile(r'<img\b[^>]*\balt="([^"]+)"')


def pictures_without_alt(outputs) -> list[str]:
    """The MIME bundles among ``outputs`` that show an image but give it no alt text."""
    bad = []
    for o in outputs or []:
        data = o.get("data", {})
        if not any(k.startswith("image/") for k in data):
            continue
        page = data.get("text/html", "")
        page = "".join(page) if isinstance(page, list) else page
        alt = ALT.search(page)
        if not (alt and alt.group(1).strip()):
            bad.append(str(data.get("text/plain", sorted(data)))[:200])
    return bad


# evaluated in the lesson's kernel (as a user expression: no cell runs, no output)
STATES = ("(lambda m: m.explorer_states() if m else {})"
          "(__import__('sys').modules.get('splinelab.widgets.transport'))")


def explorer_states(kernel) -> dict[str, dict]:
    """The kernel's ``explorer_states()`` ({} before splinelab.widgets is imported)."""
    msg_id = kernel.kc.execute("", silent=True, store_history=False,
                               user_expressions={"s": STATES})
    while True:
        reply = kernel.kc.get_shell_msg(timeout=60)
        if reply["parent_header"].get("msg_id") == msg_id:
            break
    value = reply["content"]["user_expressions"]["s"]
    if value.get("status") != "ok":
        raise AssertionError(f"explorer_states failed in the kernel: {value}")
    return ast.literal_eval(value["data"]["text/plain"])


def _diff(before: dict, after: dict) -> str:
    """What differs: the readout's changed lines, the changed controls, the frame."""
    was, now = before["readout"].splitlines(), after["readout"].splitlines()
    out = [f"readout {a!r} -> {b!r}" for a, b in zip(was, now, strict=False) if a != b]
    out += [f"{k} = {before['controls'].get(k)} -> {v}" for k, v in after["controls"].items()
            if before["controls"].get(k) != v]
    if before["frame"] != after["frame"]:
        out.append("the picture")
    return "; ".join(out)[:1000]


def check_explorers(item) -> None:
    """The rules of the module docstring, after cell ``item`` ran."""
    book = item.parent
    memory = book.__dict__.setdefault("_explorers", {"built": {}, "last": {}, "driven": {}})
    now = explorer_states(book.kernel)
    tags = item.cell.get("metadata", {}).get("tags", [])
    problems = []
    for name, state in now.items():
        if not state.pop("sent"):
            problems.append(f"{name}: its last frame sent is not its figure as it is now")
        if name not in memory["built"]:
            memory["built"][name] = state
        elif state != memory["last"][name]:
            if "check" in tags:
                problems.append(f"{name}: this check cell left it changed "
                                f"(wrap it in `with explorer.restoring():`): "
                                f"{_diff(memory['last'][name], state)}")
            else:
                memory["driven"].setdefault(name, item.name)
        if name not in memory["driven"] and state != memory["built"][name]:
            problems.append(f"{name}: no visible cell drives it, yet it is not as built: "
                            f"{_diff(memory['built'][name], state)}")
            memory["built"][name] = state       # reported once, not again by every cell
        memory["last"][name] = state
    if problems:
        raise AssertionError(f"{item.name}: " + "\n".join(problems))


@pytest.hookimpl(wrapper=True)
def pytest_runtest_call(item):
    result = yield
    nbval_cell = type(item).__name__ in ("IPyNbCell", "NbCellItem")
    outputs = getattr(item, "test_outputs", None) if nbval_cell else None
    noisy = [o.get("text", "") for o in outputs or []
             if o.get("output_type") == "stream" and o.get("name") == "stderr"]
    if noisy:
        raise AssertionError(f"{item.name} wrote warnings or other stderr output:\n"
                             + "".join(noisy)[:2000])
    bare = pictures_without_alt(outputs)
    if bare:
        raise AssertionError(f"{item.name} shows {len(bare)} picture(s) without alt text: {bare}")
    if nbval_cell and getattr(item.parent, "kernel", None) is not None:
        check_explorers(item)
    return result
