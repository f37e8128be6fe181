// Runs splinelab/widgets/figure_view.js in node with a stand-in DOM, for tests without a
// browser (tests/figure_view_node.py drives it). One JSON command per stdin line, one JSON
// answer per stdout line:
//   {"op": "render", "state": {...}}      a new view of a model with these traits -> {"view": i}
//   {"op": "set", "state": {...}}         the kernel changes traits (as ipywidgets does:
//                                         all set, then one change event per trait)
//   {"op": "msg", "content": {...}}       a custom message from the kernel
//   {"op": "event", "view": i, "type": "keydown", "props": {...}}   a DOM event on the canvas
//   {"op": "painted", "view": i}          -> the view's last paint {frame, crc, n} and the
//                                         messages it sent since the last call
//   {"op": "dom", "view": i}              -> attributes and texts of the view's elements
//   {"op": "timers"}                      run the pending timeouts
// Bytes traits travel as base64. Timers and animation frames run after every command.
import { createInterface } from "node:readline";
import { readFileSync } from "node:fs";

const rafQueue = [], timeouts = [];
globalThis.requestAnimationFrame = cb => { rafQueue.push(cb); return rafQueue.length; };
globalThis.setTimeout = (cb, ms) => { timeouts.push(cb); return timeouts.length; };
globalThis.clearTimeout = id => { if (id > 0 && id <= timeouts.length) timeouts[id - 1] = null; };
globalThis.setInterval = () => 0;

function fakeContext() {
  const calls = [];
  return new Proxy({ calls }, {
    get(target, key) {
      if (key in target) return target[key];
      if (key === "measureText") return s => ({ width: 6 * String(s).length });
      return (...args) => { calls.push(key); };
    },
    set(target, key, value) { target[key] = value; return true; },
  });
}

class Element {
  constructor(tag) {
    this.tagName = tag.toUpperCase(); this.children = []; this.style = {}; this.attrs = {};
    this.listeners = {}; this.className = ""; this.textContent = ""; this.tabIndex = -1;
    this.width = 300; this.height = 150;
    this.classList = { add: c => { this.className += " " + c; }, remove: () => {} };
  }
  set id(v) { this.attrs.id = String(v); }   // reflected, as in a DOM
  get id() { return this.attrs.id; }
  appendChild(c) { this.children.push(c); c.parentNode = this; return c; }
  append(...cs) { cs.forEach(c => this.appendChild(c)); }
  setAttribute(k, v) { this.attrs[k] = String(v); }
  getAttribute(k) { return this.attrs[k] ?? null; }
  addEventListener(type, fn) { (this.listeners[type] = this.listeners[type] || []).push(fn); }
  removeEventListener() {}
  getContext() { return this.ctx || (this.ctx = fakeContext()); }
  getBoundingClientRect() {
    const w = parseFloat(this.style.width) || this.width, h = parseFloat(this.style.height) || this.height;
    return { left: 0, top: 0, width: w, height: h, right: w, bottom: h };
  }
  setPointerCapture() {}
  focus() { document.activeElement = this; this.dispatch("focus", {}); }
  blur() { if (document.activeElement === this) document.activeElement = null; this.dispatch("blur", {}); }
  dispatch(type, props) {
    let stopped = false;
    const e = { type, target: this, timeStamp: performance.now(), defaultPrevented: false,
      preventDefault() { this.defaultPrevented = true; }, stopPropagation() { stopped = true; },
      ...props };
    for (const fn of this.listeners[type] || []) fn(e);
    return e;
  }
  walk(out = []) { out.push(this); this.children.forEach(c => c.walk(out)); return out; }
}

globalThis.document = { createElement: tag => new Element(tag), activeElement: null };
globalThis.window = globalThis;
globalThis.devicePixelRatio = 1;
globalThis.matchMedia = () => ({ addEventListener() {} });
globalThis.Image = class { set src(v) { this._src = v; queueMicrotask(() => this.onload && this.onload()); } };
globalThis.URL.createObjectURL = () => "blob:x";
globalThis.URL.revokeObjectURL = () => {};

function decode(state) {
  const out = {};
  for (const [k, v] of Object.entries(state)) {
    if (v && typeof v === "object" && "b64" in v) {
      const b = Buffer.from(v.b64, "base64");
      out[k] = new DataView(b.buffer, b.byteOffset, b.byteLength);
    } else out[k] = v;
  }
  return out;
}

class Model {
  constructor(state) { this.state = decode(state); this.handlers = {}; this.sent = []; }
  get(k) { return this.state[k]; }
  set(k, v) { this.state[k] = v; }
  save_changes() {}
  send(msg) { this.sent.push(msg); }
  on(ev, fn) { (this.handlers[ev] = this.handlers[ev] || []).push(fn); }
  kernelSet(state) {
    const s = decode(state), changed = Object.keys(s).filter(k => s[k] !== this.state[k]);
    Object.assign(this.state, s);
    for (const k of changed) for (const fn of this.handlers["change:" + k] || []) fn();
  }
  kernelMsg(content) { for (const fn of this.handlers["msg:custom"] || []) fn(content); }
}

// imported as a data: URL, so node takes it as the ES module it is (no package.json type)
const source = readFileSync(process.argv[2] || new URL("../splinelab/widgets/figure_view.js",
  import.meta.url), "utf-8");
const mod = (await import("data:text/javascript;base64," +
  Buffer.from(source).toString("base64"))).default;
const views = [];
let model = null;

async function settle() {
  for (let round = 0; round < 5; round++) {
    await new Promise(r => setImmediate(r));   // microtasks, image loads
    const cbs = rafQueue.splice(0);
    cbs.forEach(cb => cb(performance.now()));
  }
}

function canvasOf(v) { return v.el.walk().find(e => e.tagName === "CANVAS"); }

async function handle(cmd) {
  switch (cmd.op) {
    case "render": {
      if (!model || cmd.new_model) model = new Model(cmd.state);
      const el = new Element("div");
      mod.render({ model, el });
      views.push({ el, sentFrom: model.sent.length });
      await settle();
      return { view: views.length - 1 };
    }
    case "set": model.kernelSet(cmd.state); await settle(); return {};
    case "msg": model.kernelMsg(cmd.content); await settle(); return {};
    case "event": {
      const target = cmd.target === "root" ? views[cmd.view].el : canvasOf(views[cmd.view]);
      if (cmd.type === "focus") target.focus();
      else if (cmd.type === "blur") target.blur();
      else target.dispatch(cmd.type, cmd.props || {});
      await settle();
      return {};
    }
    case "timers": {
      const due = timeouts.splice(0).filter(Boolean);
      due.forEach(cb => cb());
      await settle();
      return {};
    }
    case "painted": {
      const v = views[cmd.view];
      const root = v.el.walk().find(e => e.splinelabPainted);
      const sent = model.sent.slice(v.sentFrom);
      v.sentFrom = model.sent.length;
      return { painted: root.splinelabPainted(), sent };
    }
    case "dom": {
      return { elements: views[cmd.view].el.walk().map(e => ({ tag: e.tagName, cls: e.className.trim(),
        attrs: e.attrs, text: e.textContent, tabIndex: e.tabIndex })) };
    }
    default: throw new Error("unknown op " + cmd.op);
  }
}

const rl = createInterface({ input: process.stdin });
for await (const line of rl) {
  if (!line.trim()) continue;
  let answer;
  try { answer = await handle(JSON.parse(line)); } catch (e) { answer = { error: String(e.stack || e) }; }
  process.stdout.write(JSON.stringify(answer) + "\n");
}
process.exit(0);
