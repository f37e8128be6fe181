// splinelab FigureView: paints an explorer's scene on a <canvas> in the browser.
//
// The kernel sends the static background (a PNG rendered once by matplotlib) and, per frame,
// the moving artists (2-D: CSS-pixel polylines, markers, polygons, texts; 3-D: vertices and a
// view). Dragging a 2-D handle sends the pointer to the kernel with at most one message in
// flight (stale positions are dropped: the newest one is sent when the previous frame
// arrives, and at most every PREDICTED_MOVE_MS while the browser predicts), so the kernel
// never queues work and the page's main thread stays free for pointer events. Dragging in a 3-D axes orbits it here (the
// wheel zooms) at the display's frame rate, and the view is sent back to the kernel.
// While a 2-D handle is dragged the browser does not wait for the kernel: every drag frame
// carries the pointer position it was computed for (anchor) and, when its structure is new,
// the drag Jacobian J = dF/d(pointer) of all its numbers (see Explorer.drag_jacobian); each
// pointer move is painted in the next animation frame as F(anchor) + J·(pointer - anchor)
// from the newest kernel frame (exact for artists linear in the handle, first order for the
// rest), and the kernel's frames correct it as they arrive (the kernel sends none, only an
// "exact" ack, where the prediction already matches). After the release only kernel frames
// are painted, so the final picture is the kernel's.
// window.__splinelab.views[] holds per-view paint and latency records (for measurements).

const HUB = (window.__splinelab = window.__splinelab || { views: [] });

function markerPath(ctx, shape, x, y, s) {
  const r = s / 2;
  ctx.beginPath();
  switch (shape) {
    case "s": ctx.rect(x - r, y - r, s, s); break;
    case "D": case "d":
      ctx.moveTo(x, y - r * 1.2); ctx.lineTo(x + r * 1.2, y); ctx.lineTo(x, y + r * 1.2);
      ctx.lineTo(x - r * 1.2, y); ctx.closePath(); break;
    case "^": ctx.moveTo(x, y - r); ctx.lineTo(x + r, y + r); ctx.lineTo(x - r, y + r); ctx.closePath(); break;
    case "v": ctx.moveTo(x, y + r); ctx.lineTo(x + r, y - r); ctx.lineTo(x - r, y - r); ctx.closePath(); break;
    case "<": ctx.moveTo(x - r, y); ctx.lineTo(x + r, y - r); ctx.lineTo(x + r, y + r); ctx.closePath(); break;
    case ">": ctx.moveTo(x + r, y); ctx.lineTo(x - r, y - r); ctx.lineTo(x - r, y + r); ctx.closePath(); break;
    case "x": case "X": ctx.moveTo(x - r, y - r); ctx.lineTo(x + r, y + r); ctx.moveTo(x - r, y + r); ctx.lineTo(x + r, y - r); break;
    case "+": case "P": ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); ctx.moveTo(x, y - r); ctx.lineTo(x, y + r); break;
    case "|": ctx.moveTo(x, y - r); ctx.lineTo(x, y + r); break;
    case "_": ctx.moveTo(x - r, y); ctx.lineTo(x + r, y); break;
    case ".": ctx.arc(x, y, r * 0.5, 0, 2 * Math.PI); break;
    case ",": ctx.rect(x - 0.5, y - 0.5, 1, 1); break;
    default: ctx.arc(x, y, r, 0, 2 * Math.PI);
  }
}

function strokeStyle(ctx, color, lw, dash) {
  ctx.strokeStyle = color; ctx.lineWidth = lw; ctx.setLineDash(dash || []);
  ctx.lineJoin = "round"; ctx.lineCap = dash && dash.length ? "butt" : "round";
}

function polyline(ctx, pts, n, stride) {
  // NaN-separated runs, as matplotlib's NaN breaks
  ctx.beginPath();
  let pen = false;
  for (let k = 0; k < n; k++) {
    const x = pts[k * stride], y = pts[k * stride + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y)) { pen = false; continue; }
    if (pen) ctx.lineTo(x, y); else { ctx.moveTo(x, y); pen = true; }
  }
}

function drawMarkers(ctx, m, pts, n, stride) {
  const shape = m.shape, open = ["x", "X", "+", "P", "|", "_"].includes(shape);
  for (let k = 0; k < n; k++) {
    const x = pts[k * stride], y = pts[k * stride + 1];
    if (!Number.isFinite(x) || !Number.isFinite(y)) continue;
    markerPath(ctx, shape, x, y, m.size);
    if (m.fc && !open) { ctx.fillStyle = m.fc; ctx.fill(); }
    if (m.ec && m.ew > 0) { strokeStyle(ctx, m.ec, open ? Math.max(m.ew, 1) : m.ew, []); ctx.stroke(); }
    else if (open && m.fc) { strokeStyle(ctx, m.fc, 1, []); ctx.stroke(); }
  }
}

function drawText(ctx, it, data) {
  ctx.save();
  ctx.font = `${it.size}px "DejaVu Sans", Verdana, sans-serif`;
  ctx.fillStyle = it.color || "black";
  ctx.textAlign = { left: "left", right: "right", center: "center" }[it.ha] || "left";
  ctx.textBaseline = { top: "top", bottom: "bottom", center: "middle", baseline: "alphabetic",
    center_baseline: "middle" }[it.va] || "alphabetic";
  ctx.translate(data[it.o], data[it.o + 1]);
  if (it.rot) ctx.rotate(-it.rot * Math.PI / 180);
  ctx.fillText(it.s, 0, 0);
  ctx.restore();
}

function draw2d(ctx, ax, data) {
  const [x0, y0, x1, y1] = ax.bbox;
  for (const it of ax.items) {
    ctx.save();
    if (it.clip) { ctx.beginPath(); ctx.rect(x0, y0, x1 - x0, y1 - y0); ctx.clip(); }
    if (it.t === "line") {
      const pts = data.subarray(it.o, it.o + 2 * it.n);
      if (it.lw) { polyline(ctx, pts, it.n, 2); strokeStyle(ctx, it.color, it.lw, it.dash); ctx.stroke(); }
      if (it.marker) drawMarkers(ctx, it.marker, pts, it.n, 2);
    } else if (it.t === "poly") {
      let o = it.o;
      it.rings.forEach((n, k) => {
        const pts = data.subarray(o, o + 2 * n); o += 2 * n;
        polyline(ctx, pts, n, 2);
        if (!it.open) ctx.closePath();
        const fc = it.fc[k];
        if (fc) { ctx.fillStyle = fc; ctx.fill(); }
        if (it.ec && it.lw > 0) { strokeStyle(ctx, it.ec, it.lw, []); ctx.stroke(); }
      });
    } else if (it.t === "text") {
      drawText(ctx, it, data);
    }
    ctx.restore();
  }
}

// ---------------------------------------------------------------------------- 3-D
function camera(ax, view) {
  const el = view.elev * Math.PI / 180, az = view.azim * Math.PI / 180;
  const e3 = [Math.cos(el) * Math.cos(az), Math.cos(el) * Math.sin(az), Math.sin(el)];
  const e1 = [-Math.sin(az), Math.cos(az), 0];
  const e2 = [e3[1] * e1[2] - e3[2] * e1[1], e3[2] * e1[0] - e3[0] * e1[2], e3[0] * e1[1] - e3[1] * e1[0]];
  const c = ax.lims.map(l => (l[0] + l[1]) / 2);
  const s = ax.lims.map((l, k) => ax.aspect[k] / Math.max(l[1] - l[0], 1e-12));
  const [x0, y0, x1, y1] = ax.bbox;
  const radius = 0.5 * Math.hypot(...ax.aspect);
  const scale = 0.5 * Math.min(x1 - x0, y1 - y0) / radius * (view.zoom || 1) * 0.95;
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  return (p, out, k) => {
    const u = (p[0] - c[0]) * s[0], v = (p[1] - c[1]) * s[1], w = (p[2] - c[2]) * s[2];
    out[k] = cx + scale * (u * e1[0] + v * e1[1] + w * e1[2]);
    out[k + 1] = cy - scale * (u * e2[0] + v * e2[1] + w * e2[2]);
    out[k + 2] = u * e3[0] + v * e3[1] + w * e3[2];  // toward the viewer
  };
}

function rgbaOf(d, o) {
  return `rgba(${Math.round(d[o] * 255)},${Math.round(d[o + 1] * 255)},${Math.round(d[o + 2] * 255)},${d[o + 3]})`;
}

function projectAll(proj, data, o, n) {
  const out = new Float32Array(3 * n), p = [0, 0, 0];
  for (let k = 0; k < n; k++) {
    p[0] = data[o + 3 * k]; p[1] = data[o + 3 * k + 1]; p[2] = data[o + 3 * k + 2];
    proj(p, out, 3 * k);
  }
  return out;
}

function drawBox(ctx, ax, proj) {
  const L = ax.lims, corner = (i, j, k) => [L[0][i], L[1][j], L[2][k]];
  const q = new Float32Array(3), a = [], out = [];
  ctx.save();
  strokeStyle(ctx, "rgba(0,0,0,0.25)", 0.8, []);
  const edges = [];
  for (const d of [0, 1, 2]) for (const i of [0, 1]) for (const j of [0, 1]) {
    const lo = [0, 0, 0], hi = [0, 0, 0];
    const others = [0, 1, 2].filter(x => x !== d);
    lo[others[0]] = hi[others[0]] = i; lo[others[1]] = hi[others[1]] = j; hi[d] = 1;
    const p0 = new Float32Array(3), p1 = new Float32Array(3);
    proj(corner(...lo), p0, 0); proj(corner(...hi), p1, 0);
    ctx.beginPath(); ctx.moveTo(p0[0], p0[1]); ctx.lineTo(p1[0], p1[1]); ctx.stroke();
    edges.push({ d, lo, hi, p0, p1 });
  }
  // ticks: for each axis the box edge lowest on the screen (z: the leftmost); labels are
  // skipped where they would overlap one already drawn, so they never collide
  const placed = [];
  ctx.font = `10px "DejaVu Sans", Verdana, sans-serif`;
  ctx.fillStyle = "rgba(0,0,0,0.75)";
  const [bx0, by0, bx1, by1] = ax.bbox, mid = [(bx0 + bx1) / 2, (by0 + by1) / 2];
  ["x", "y", "z"].forEach((name, d) => {
    const cands = edges.filter(e => e.d === d);
    const key = e => d === 2 ? (e.p0[0] + e.p1[0]) : -(e.p0[1] + e.p1[1]);
    cands.sort((a, b) => key(a) - key(b));
    const e = cands[0];
    const ticks = (ax.ticks[name] || []);
    const span = L[d][1] - L[d][0];
    const label = (txt, x, y, bold) => {
      const w = ctx.measureText(txt).width, h = 11;
      const box = [x - w / 2 - 2, y - h / 2 - 1, x + w / 2 + 2, y + h / 2 + 1];
      if (placed.some(b => !(box[2] < b[0] || box[0] > b[2] || box[3] < b[1] || box[1] > b[3]))) return;
      placed.push(box);
      ctx.font = `${bold ? "11px" : "10px"} "DejaVu Sans", Verdana, sans-serif`;
      ctx.textAlign = "center"; ctx.textBaseline = "middle"; ctx.fillText(txt, x, y);
    };
    const dirx = (e.p0[0] + e.p1[0]) / 2 - mid[0], diry = (e.p0[1] + e.p1[1]) / 2 - mid[1];
    const dn = Math.hypot(dirx, diry) || 1, ox = 14 * dirx / dn, oy = 14 * diry / dn;
    for (const [v, txt] of ticks) {
      const f = span > 0 ? (v - L[d][0]) / span : 0;
      const x = e.p0[0] + f * (e.p1[0] - e.p0[0]), y = e.p0[1] + f * (e.p1[1] - e.p0[1]);
      label(txt, x + ox, y + oy, false);
    }
    label(ax.labels[d], (e.p0[0] + e.p1[0]) / 2 + 2.2 * ox, (e.p0[1] + e.p1[1]) / 2 + 2.2 * oy, true);
  });
  ctx.restore();
}

function draw3d(ctx, ax, data, view) {
  const proj = camera(ax, view);
  const [x0, y0, x1, y1] = ax.bbox;
  ctx.save();
  ctx.beginPath(); ctx.rect(x0, y0, x1 - x0, y1 - y0); ctx.clip();
  drawBox(ctx, ax, proj);
  const prims = [];  // painter's algorithm over faces and line segments together
  for (const it of ax.items) {
    if (it.t === "poly3") {
      const n = it.rings.reduce((a, b) => a + b, 0);
      const P = projectAll(proj, data, it.o, n);
      let k0 = 0;
      it.rings.forEach((m, f) => {
        let depth = 0;
        for (let k = k0; k < k0 + m; k++) depth += P[3 * k + 2];
        if (!it.fcs) it.fcs = it.rings.map((_, g) => rgbaOf(data, it.fc + 4 * g));  // once per frame
        prims.push({ kind: 0, P, k0, m, depth: depth / m, fc: it.fcs[f], it });
        k0 += m;
      });
    } else if (it.t === "seg3") {
      const n = it.rings.reduce((a, b) => a + b, 0);
      const P = projectAll(proj, data, it.o, n);
      let k0 = 0;
      for (const m of it.rings) {
        for (let k = k0; k < k0 + m - 1; k++) {
          if (!Number.isFinite(P[3 * k]) || !Number.isFinite(P[3 * k + 3])) continue;
          prims.push({ kind: 1, P, k, depth: (P[3 * k + 2] + P[3 * k + 5]) / 2 + 1e-4, it });
        }
        k0 += m;
      }
    } else if (it.t === "line3") {
      const P = projectAll(proj, data, it.o, it.n);
      prims.push({ kind: 2, P, depth: Infinity, it });
    }
  }
  prims.sort((a, b) => a.depth - b.depth);
  // runs of consecutive primitives with one style become one path: one fill or stroke per
  // run instead of one per face or segment (what keeps a dense wireframe at the frame rate)
  for (let r = 0; r < prims.length;) {
    const q0 = prims[r], it = q0.it;
    let e = r + 1;
    if (q0.kind !== 2) {
      while (e < prims.length && prims[e].kind === q0.kind && prims[e].it === it
             && (q0.kind === 1 || prims[e].fc === q0.fc)) e++;
    }
    if (q0.kind === 0) {
      ctx.beginPath();
      for (let j = r; j < e; j++) {
        const q = prims[j];
        for (let k = q.k0; k < q.k0 + q.m; k++) {
          if (k === q.k0) ctx.moveTo(q.P[3 * k], q.P[3 * k + 1]); else ctx.lineTo(q.P[3 * k], q.P[3 * k + 1]);
        }
        ctx.closePath();
      }
      ctx.fillStyle = q0.fc; ctx.fill();
      if (it.ec && it.lw > 0) { strokeStyle(ctx, it.ec, it.lw, []); ctx.stroke(); }
      else { strokeStyle(ctx, q0.fc, 0.6, []); ctx.stroke(); }  // no hairline gaps between faces
    } else if (q0.kind === 1) {
      ctx.beginPath();
      for (let j = r; j < e; j++) {
        const q = prims[j];
        ctx.moveTo(q.P[3 * q.k], q.P[3 * q.k + 1]); ctx.lineTo(q.P[3 * q.k + 3], q.P[3 * q.k + 4]);
      }
      strokeStyle(ctx, it.color, it.lw, it.dash); ctx.stroke();
    } else {
      if (it.lw) { polyline(ctx, q0.P, it.n, 3); strokeStyle(ctx, it.color, it.lw, it.dash); ctx.stroke(); }
      if (it.marker) drawMarkers(ctx, it.marker, q0.P, it.n, 3);
    }
    r = e;
  }
  if (ax.title) {
    ctx.font = `12px "DejaVu Sans", Verdana, sans-serif`; ctx.fillStyle = "black";
    ctx.textAlign = "center"; ctx.textBaseline = "top"; ctx.fillText(ax.title, (x0 + x1) / 2, y0 + 2);
  }
  ctx.restore();
}

const KEY_STEP_PX = 4;   // one arrow key press moves a handle this far (Shift: ten times)
const LIVE_MS = 1000;    // the live region changes at most this often (a screen reader's pace)

// a drag stays this far inside its axes (so the handle never leaves the view and the view
// never has to refit at the release)
function inset(b) {
  const mx = 0.06 * (b[2] - b[0]), my = 0.06 * (b[3] - b[1]);
  return [b[0] + mx, b[1] + my, b[2] - mx, b[3] - my];
}
function clamp(b, x, y) {
  return b ? [Math.max(b[0], Math.min(b[2], x)), Math.max(b[1], Math.min(b[3], y))] : [x, y];
}

let CRC_TABLE = null;
function crc32(f32) {
  if (!CRC_TABLE) {
    CRC_TABLE = new Uint32Array(256);
    for (let n = 0; n < 256; n++) {
      let c = n;
      for (let k = 0; k < 8; k++) c = c & 1 ? 0xEDB88320 ^ (c >>> 1) : c >>> 1;
      CRC_TABLE[n] = c >>> 0;
    }
  }
  const b = new Uint8Array(f32.buffer, f32.byteOffset, f32.byteLength);
  let c = 0xFFFFFFFF;
  for (let i = 0; i < b.length; i++) c = CRC_TABLE[(c ^ b[i]) & 0xFF] ^ (c >>> 8);
  return (c ^ 0xFFFFFFFF) >>> 0;
}

// ---------------------------------------------------------------------------- widget
function render({ model, el }) {
  const root = document.createElement("div");
  root.className = "splinelab-figure";
  const canvas = document.createElement("canvas");
  canvas.className = "splinelab-canvas";
  canvas.style.touchAction = "none";
  canvas.style.display = "block";
  canvas.tabIndex = 0;
  root.appendChild(canvas);
  el.appendChild(root);
  const ctx = canvas.getContext("2d");
  const stats = { paints: [], latencies: [], exact: [], kernel_ms: [], rtt: [], sent: 0,
    frames: 0, predicted: 0, el: root };
  HUB.views.push(stats);
  root.splinelabStats = stats;
  // the kernel frame number and CRC-32 of the numbers the last paint drew (what tests
  // compare with the kernel's own frame: zlib.crc32 of its float32 buffer)
  root.splinelabPainted = () => stats.painted ? { frame: stats.painted.frame,
    predicted: stats.painted.predicted, crc: crc32(stats.painted.nums), n: stats.painted.nums.length } : null;
  root.splinelabReceived = () => {   // the model's frame now (what the kernel last sent)
    const text = model.get("scene"), dv = model.get("scene_data");
    if (!text || !dv) return null;
    const sc = JSON.parse(text);
    const f = new Float32Array(dv.buffer.slice(dv.byteOffset, dv.byteOffset + dv.byteLength));
    const nums = sc.jac ? f.subarray(0, sc.jac.o) : f;
    return { frame: sc.frame, crc: crc32(nums), n: nums.length };
  };
  root.splinelabAxes = () => scene ? scene.axes.map(a => ({ kind: a.kind, bbox: a.bbox, i: a.i })) : null;

  let scene = null, data = new Float32Array(0), bg = null, bgKey = null;
  let dpr = window.devicePixelRatio || 1;
  const views = {};          // 3-D axes index -> {elev, azim, zoom, rev}
  let seq = 0, inflight = [], latest = null, pending = [], frameSeq = -1;
  let frameNo = -1, paintedNo = -1;  // the kernel's frame number: loaded, last painted
  let dragging = false, orbit = null, lastViewSent = 0, viewTimer = null, dragBox = null;
  let dirty = false;
  // drag prediction: jac = {key, x, y} (columns), base = {key, anchor} of the newest frame,
  // pointer = the newest pointer position, pred = the predicted numbers (reused buffer)
  let jac = null, base = null, pointer = null, pred = null, exactPending = [];

  // no DOM or style writes on the paint path unless the size changed (each one would make
  // the browser recompute the style of a whole notebook page, every frame)
  let cssSize = "";
  function size() {
    const [W, H] = model.get("size");
    if (canvas.width !== Math.round(W * dpr) || canvas.height !== Math.round(H * dpr)) {
      canvas.width = Math.round(W * dpr); canvas.height = Math.round(H * dpr);
    }
    if (cssSize !== W + "x" + H) {
      cssSize = W + "x" + H;
      canvas.style.width = W + "px"; canvas.style.height = H + "px";
    }
  }

  function loadBackground() {
    const dv = model.get("background");
    const key = model.get("background_id");
    if (!dv || dv.byteLength === 0 || key === bgKey) return;
    bgKey = key;
    const blob = new Blob([new Uint8Array(dv.buffer, dv.byteOffset, dv.byteLength)], { type: "image/png" });
    const url = URL.createObjectURL(blob);
    const img = new Image();
    img.onload = () => { bg = img; URL.revokeObjectURL(url); schedule(); };
    img.src = url;
  }

  // A frame is the pair (scene text, number buffer): when only numbers change (a slider, a
  // menu, a call from code) the text can be the same while the buffer is new, so the view
  // reloads when either trait changes (coalesced: both usually arrive in one message) and
  // always paints the model's current pair, never a remembered one.
  let frameQueued = false;
  function frameChanged() {
    if (frameQueued) return;
    frameQueued = true;
    queueMicrotask(() => { frameQueued = false; loadScene(); });
  }

  function loadScene() {
    const text = model.get("scene");
    if (!text) return;
    scene = JSON.parse(text);
    const dv = model.get("scene_data");
    data = dv && dv.byteLength ? new Float32Array(dv.buffer.slice(dv.byteOffset, dv.byteOffset + dv.byteLength))
      : new Float32Array(0);
    if (scene.jac) {
      const n = scene.jac.o;
      jac = { key: scene.key, x: data.subarray(n, 2 * n), y: data.subarray(2 * n, 3 * n) };
      data = data.subarray(0, n);
    }
    base = (dragging && scene.anchor && jac && jac.key === scene.key && jac.x.length === data.length)
      ? { anchor: scene.anchor } : null;
    for (const ax of scene.axes) {
      if (ax.kind !== "3d") continue;
      const v = views[ax.i];
      if (!v || ax.view.rev > v.rev) views[ax.i] = { elev: ax.view.elev, azim: ax.view.azim, zoom: v ? v.zoom : 1, rev: ax.view.rev };
    }
    if (typeof scene.seq === "number") frameSeq = Math.max(frameSeq, scene.seq);
    frameNo = typeof scene.frame === "number" ? scene.frame : frameNo + 1;
    const now = performance.now();
    for (const p of exactPending.filter(p => p.seq <= frameSeq)) stats.exact.push({ ms: now - p.t, t: now });
    exactPending = exactPending.filter(p => p.seq > frameSeq);
    if (typeof scene.kernel_ms === "number" && scene.seq > 0) stats.kernel_ms.push(scene.kernel_ms);
    stats.frames += 1;
    ack(scene.seq);
    answered(scene.seq);
    schedule();
  }

  function schedule() {
    if (!dirty) { dirty = true; requestAnimationFrame(paint); }
  }

  function paint(now) {
    dirty = false;
    if (!scene) return;
    const t = performance.now();
    size();
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.fillStyle = "white";
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    if (bg) ctx.drawImage(bg, 0, 0, scene.size[0], scene.size[1]);
    // while dragging with a valid Jacobian: the frame predicted at the newest pointer
    const predicting = dragging && base && pointer && jac;
    let nums = data;
    if (predicting) {
      const dx = pointer[0] - base.anchor[0], dy = pointer[1] - base.anchor[1];
      if (!pred || pred.length !== data.length) pred = new Float32Array(data.length);
      const jx = jac.x, jy = jac.y;
      for (let k = 0; k < data.length; k++) pred[k] = data[k] + jx[k] * dx + jy[k] * dy;
      nums = pred;
      stats.predicted += 1;
    }
    for (const ax of scene.axes) {
      if (ax.kind === "3d") draw3d(ctx, ax, nums, views[ax.i]);
      else draw2d(ctx, ax, nums);
    }
    if (hasFocus) drawFocus();
    const kernelNew = frameNo !== paintedNo;
    paintedNo = frameNo;
    stats.painted = { frame: frameNo, predicted: !!predicting, nums };
    // every pointer move the painted state already includes gets its mouse-to-pixels time
    // (a predicted paint includes every move so far)
    const shown = p => p.local || predicting || p.seq <= frameSeq;
    const done = pending.filter(shown);
    pending = pending.filter(p => !shown(p));
    for (const p of done) stats.latencies.push({ ms: t - p.t, local: !!p.local, predicted: !p.local && !!predicting && p.seq > frameSeq, t });
    stats.paints.push({ t, kernel: kernelNew, local: done.some(p => p.local),
      predicted: !!predicting && done.some(p => !p.local) });
  }

  function pos(e) {
    const r = canvas.getBoundingClientRect();
    const [W, H] = model.get("size");
    return [(e.clientX - r.left) * W / r.width, (e.clientY - r.top) * H / r.height];
  }

  function axesAt(x, y) {
    if (!scene) return null;
    for (const ax of scene.axes) {
      const [x0, y0, x1, y1] = ax.bbox;
      if (x >= x0 && x <= x1 && y >= y0 && y <= y1) return ax;
    }
    return null;
  }

  function send(msg) { stats.sent += 1; model.send(msg); }

  // at most MAX_INFLIGHT pointer messages wait for the kernel; newer positions replace an
  // unsent one, so the kernel never works through a backlog of stale positions
  const MAX_INFLIGHT = 2;
  // while the browser predicts a drag, the kernel is asked at most this often
  const PREDICTED_MOVE_MS = 100;
  let lastMoveAt = -Infinity, paceTimer = null;
  function flush() {
    // with a drag prediction the paint does not wait for the kernel: one message in flight
    // is enough and halves the traffic on the page's main thread
    if (inflight.length >= (base ? 1 : MAX_INFLIGHT) || latest === null) return;
    const gap = performance.now() - lastMoveAt;
    if (base && gap < PREDICTED_MOVE_MS) {  // the paint does not need the kernel: pace it
      if (!paceTimer) paceTimer = setTimeout(() => { paceTimer = null; flush(); },
                                             PREDICTED_MOVE_MS - gap);
      return;
    }
    lastMoveAt = performance.now();
    inflight.push({ seq: latest.seq, at: performance.now() });
    send({ type: "move", x: latest.x, y: latest.y, seq: latest.seq });
    latest = null;
  }

  function ack(s) {
    if (typeof s !== "number") return;
    const now = performance.now();
    const done = inflight.filter(m => m.seq <= s);
    for (const m of done) stats.rtt.push(now - m.at);
    inflight = inflight.filter(m => m.seq > s);
    flush();
  }

  setInterval(() => {  // a lost reply must not freeze the drag
    const now = performance.now();
    if (inflight.length && now - inflight[0].at > 500) { inflight = []; flush(); }
  }, 250);

  function sendView(i) {
    const v = views[i];
    send({ type: "view", axes: i, elev: v.elev, azim: v.azim, zoom: v.zoom });
    lastViewSent = performance.now();
  }

  // ---------------------------------------------------------------- keyboard and text
  // Tab / Shift+Tab step through the frame's handles and 3-D views (past the ends focus
  // leaves the canvas as usual); arrow keys move the selected handle by KEY_STEP_PX (Shift:
  // ten times) as press, move, release: the kernel's drag path. On a 3-D view arrow keys
  // orbit and + / - zoom. A ring on the canvas shows the selection while it has focus.
  canvas.setAttribute("role", "application");
  canvas.setAttribute("data-lm-suppress-shortcuts", "true");  // keys are the figure's, not the notebook's
  canvas.setAttribute("aria-roledescription", "interactive figure");
  const live = document.createElement("div");
  live.className = "splinelab-live";
  live.setAttribute("aria-live", "polite");
  HUB.ids = (HUB.ids || 0) + 1;
  live.id = "splinelab-live-" + HUB.ids;
  canvas.setAttribute("aria-describedby", live.id);
  root.appendChild(live);
  const setLabel = () => canvas.setAttribute("aria-label", model.get("label") || "interactive figure");
  setLabel();
  model.on("change:label", setLabel);

  // the live region: at most one update per LIVE_MS, the last one never lost, and at once
  // when the kernel has answered the message that ended a move (a release, a keyboard
  // step: ``announceAt`` is its sequence number; the kernel sends the text before the frame)
  let liveAt = -Infinity, liveTimer = null, announceAt = 0;
  function say(text) {
    clearTimeout(liveTimer); liveTimer = null;
    if (live.textContent !== text) live.textContent = text;
    liveAt = performance.now();
  }
  function announce() {
    const wait = LIVE_MS - (performance.now() - liveAt);
    if (wait <= 0) say(model.get("description") || "");
    else if (!liveTimer) liveTimer = setTimeout(() => say(model.get("description") || ""), wait);
  }
  function answered(s) {
    if (announceAt && typeof s === "number" && s >= announceAt) {
      announceAt = 0;
      say(model.get("description") || "");
    }
    kbAnswered(s);
  }
  model.on("change:description", announce);
  say(model.get("description") || "");

  let focusKey = null, hasFocus = false;
  function items() {
    if (!scene) return [];
    const hs = (scene.handles || []).map(h => ({ key: "h" + h[0], label: h[0], x: h[1], y: h[2], text: h[3] }));
    const vs = scene.axes.filter(a => a.kind === "3d").map(a => ({ key: "v" + a.i, ax: a,
      text: `3-D view ${a.title || ""}`.trim() + ": arrow keys turn it, + and - zoom" }));
    return hs.concat(vs);
  }
  function focused() { return items().find(it => it.key === focusKey) || null; }
  root.splinelabFocus = () => { const it = focused(); return it && { label: it.label || null, view: it.ax ? it.ax.i : null }; };
  canvas.addEventListener("focus", () => {
    hasFocus = true;
    const list = items();
    if (!focused() && list.length) focusKey = list[0].key;
    const it = focused();
    if (it) say(it.text);
    schedule();
  });
  canvas.addEventListener("blur", () => { hasFocus = false; schedule(); });

  // one keyboard move in flight: further steps add up and go when the kernel has answered
  let kbSeq = 0, kbQueued = null;
  function kbMove(dx, dy) {
    const h = focused();
    if (!h || !h.label) return;
    if (kbSeq) { kbQueued = { dx: (kbQueued ? kbQueued.dx : 0) + dx, dy: (kbQueued ? kbQueued.dy : 0) + dy }; return; }
    const hax = scene.axes.find(a => a.i === scene.handle_axes) || axesAt(h.x, h.y);
    const [x1, y1] = hax ? clamp(inset(hax.bbox), h.x + dx, h.y + dy) : [h.x + dx, h.y + dy];
    seq += 1; send({ type: "press", x: h.x, y: h.y, seq, handle: h.label });
    seq += 1; send({ type: "move", x: x1, y: y1, seq });
    seq += 1; send({ type: "release", x: x1, y: y1, seq });
    kbSeq = seq;
    announceAt = seq;
  }
  function kbAnswered(s) {
    if (!kbSeq || typeof s !== "number" || s < kbSeq) return;
    kbSeq = 0;
    if (kbQueued) { const q = kbQueued; kbQueued = null; kbMove(q.dx, q.dy); }
  }
  canvas.addEventListener("keydown", e => {
    const list = items();
    if (!list.length) return;
    let k = list.findIndex(it => it.key === focusKey);
    if (e.key === "Tab") {
      const next = k < 0 ? (e.shiftKey ? list.length - 1 : 0) : k + (e.shiftKey ? -1 : 1);
      if (next < 0 || next >= list.length) { focusKey = null; return; }   // leave the canvas
      e.preventDefault(); e.stopPropagation();
      focusKey = list[next].key;
      say(list[next].text);
      schedule();
      return;
    }
    const it = k >= 0 ? list[k] : null;
    if (!it) return;
    const big = e.shiftKey ? 10 : 1;
    const dir = { ArrowLeft: [-1, 0], ArrowRight: [1, 0], ArrowUp: [0, -1], ArrowDown: [0, 1] }[e.key];
    if (it.label && dir) {
      e.preventDefault(); e.stopPropagation();
      kbMove(dir[0] * KEY_STEP_PX * big, dir[1] * KEY_STEP_PX * big);
    } else if (it.ax) {
      const v = views[it.ax.i];
      if (dir) { v.azim -= 5 * big * dir[0]; v.elev = Math.max(-90, Math.min(90, v.elev - 5 * big * dir[1])); }
      else if (e.key === "+" || e.key === "=") v.zoom = Math.min(8, (v.zoom || 1) * 1.15);
      else if (e.key === "-" || e.key === "_") v.zoom = Math.max(0.2, (v.zoom || 1) / 1.15);
      else return;
      e.preventDefault(); e.stopPropagation();
      pending.push({ local: true, t: e.timeStamp });
      schedule();
      sendView(it.ax.i);
      say(`view: elevation ${Math.round(v.elev)}°, azimuth ${Math.round(v.azim)}°, ` +
          `zoom ${(v.zoom || 1).toFixed(2)}`);
    }
  });

  function drawFocus() {
    const it = focused();
    if (!it) return;
    ctx.save();
    ctx.setLineDash([]);
    for (const [color, width] of [["white", 5], ["black", 2]]) {  // visible on any colour
      ctx.strokeStyle = color; ctx.lineWidth = width; ctx.beginPath();
      if (it.label) ctx.arc(it.x, it.y, 11, 0, 2 * Math.PI);
      else { const [x0, y0, x1, y1] = it.ax.bbox; ctx.rect(x0 - 3, y0 - 3, x1 - x0 + 6, y1 - y0 + 6); }
      ctx.stroke();
    }
    ctx.restore();
  }

  // the explorer's own controls get accessible names: ipywidgets' slider handles
  // (role=slider) carry none and the Play widget's buttons are bare icons
  function labelControls(box) {
    for (const w of box.querySelectorAll(".widget-slider, .jupyter-widget-slider")) {
      const name = (w.querySelector(".widget-label") || {}).textContent;
      for (const h of w.querySelectorAll("[role=slider]")) {
        if (name && h.getAttribute("aria-label") !== name.trim()) h.setAttribute("aria-label", name.trim());
      }
    }
    for (const b of box.querySelectorAll(".widget-play button, .jupyter-widget-play button")) {
      if (b.getAttribute("aria-label") || b.textContent.trim()) continue;
      const icon = b.querySelector("i") ? b.querySelector("i").className : "";
      const what = ["play", "pause", "stop", "repeat"].find(n => icon.includes("fa-" + n)) || "play";
      b.setAttribute("aria-label", what);
    }
  }
  let labelTries = 0;
  function watchControls() {
    const box = el.isConnected && el.closest ? el.closest(".widget-vbox") : null;
    if (!box) { if (labelTries++ < 600 && el.closest) requestAnimationFrame(watchControls); return; }
    labelControls(box);
    if (typeof MutationObserver === "function") {
      new MutationObserver(() => labelControls(box)).observe(box, { childList: true, subtree: true });
    }
  }
  watchControls();

  canvas.addEventListener("pointerdown", e => {
    if (e.button !== 0) return;
    const [x, y] = pos(e);
    const ax = axesAt(x, y);
    if (!ax) return;
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
    if (ax.kind === "3d") {
      const v = views[ax.i];
      orbit = { i: ax.i, x, y, elev: v.elev, azim: v.azim };
      return;
    }
    dragging = true;
    dragBox = inset(ax.bbox);
    jac = null; base = null; pointer = null;
    seq += 1;
    inflight = [{ seq, at: performance.now() }];
    send({ type: "press", x, y, seq });
  });

  canvas.addEventListener("pointermove", e => {
    if (!orbit && !dragging) return;
    let [x, y] = pos(e);
    if (dragging) [x, y] = clamp(dragBox, x, y);   // the handle stays in view, under the edge
    if (orbit) {
      const v = views[orbit.i];
      v.azim = orbit.azim - 0.5 * (x - orbit.x);
      v.elev = Math.max(-90, Math.min(90, orbit.elev + 0.5 * (y - orbit.y)));
      pending.push({ local: true, t: e.timeStamp });
      schedule();
      // the kernel follows an orbit twice a second (and at the release): its answer (sliders,
      // a re-projected 2-D view) costs the page more than the orbit itself
      if (performance.now() - lastViewSent > 500) sendView(orbit.i);
      return;
    }
    seq += 1;
    pending.push({ seq, t: e.timeStamp });
    exactPending.push({ seq, t: e.timeStamp });
    latest = { x, y, seq };
    pointer = [x, y];
    if (base) schedule();   // paint the prediction now, not when the kernel answers
    flush();
  });

  const end = e => {
    if (orbit) { sendView(orbit.i); orbit = null; }
    if (dragging) {
      dragging = false;
      jac = null; base = null; pointer = null;
      schedule();
      if (latest !== null) { send({ type: "move", x: latest.x, y: latest.y, seq: latest.seq }); latest = null; }
      const [x, y] = clamp(dragBox, ...pos(e));
      seq += 1;
      announceAt = seq;
      send({ type: "release", x, y, seq });
    }
  };
  canvas.addEventListener("pointerup", end);
  canvas.addEventListener("pointercancel", end);

  canvas.addEventListener("wheel", e => {
    const [x, y] = pos(e);
    const ax = axesAt(x, y);
    if (!ax || ax.kind !== "3d") return;
    e.preventDefault();
    const v = views[ax.i];
    v.zoom = Math.max(0.2, Math.min(8, (v.zoom || 1) * Math.exp(-0.0015 * e.deltaY)));
    pending.push({ local: true, t: e.timeStamp });
    schedule();
    clearTimeout(viewTimer);
    viewTimer = setTimeout(() => sendView(ax.i), 150);
  }, { passive: false });

  model.on("msg:custom", msg => {
    // the kernel handled a message that changed nothing: nothing to repaint for it
    // (with exact: the state is the one the drag prediction already shows)
    if (msg && msg.type === "ack") {
      pending = pending.filter(p => p.local || p.seq > msg.seq);
      if (msg.exact) {
        const now = performance.now();
        for (const p of exactPending.filter(p => p.seq <= msg.seq)) stats.exact.push({ ms: now - p.t, t: now });
        exactPending = exactPending.filter(p => p.seq > msg.seq);
        stats.skipped = (stats.skipped || 0) + 1;
      }
      ack(msg.seq);
      answered(msg.seq);
    }
  });
  model.on("change:scene", frameChanged);
  model.on("change:scene_data", frameChanged);
  model.on("change:background_id", loadBackground);
  model.on("change:size", schedule);

  const mq = window.matchMedia ? window.matchMedia(`(resolution: ${dpr}dppx)`) : null;
  const onDpr = () => {
    dpr = window.devicePixelRatio || 1;
    model.set("dpr", dpr); model.save_changes(); schedule();
  };
  if (dpr !== model.get("dpr")) onDpr();
  if (mq && mq.addEventListener) mq.addEventListener("change", onDpr);

  size();
  loadBackground();
  loadScene();
  return () => {
    const k = HUB.views.indexOf(stats);
    if (k >= 0) HUB.views.splice(k, 1);
  };
}

export default { render };
