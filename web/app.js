// The live page: the arena drawn from the run's own channels (robots and contour from
// /scene, the field from /function/grid, the numbers from /metrics), a pen that draws outlines
// the run fits and broadcasts (/draw_shape), the shipped shapes (/switch_shape) and the
// tunable gains (parameters), all through the Foxglove protocol the run serves.

import { FoxgloveClient } from "./protocol.js";


const $ = (id) => document.getElementById(id);
const canvas = $("arena");
const ctx = canvas.getContext("2d");

// Points a drawing may have at most (the server refuses more, with the same words).
const MAX_POINTS = 20000;
// A stroke released this close to its start (px, or a share of its size) closes.
const CLOSE_PX = 24;
const CLOSE_SHARE = 0.12;

const state = {
  client: null,
  arena: null,            // {minX, minY, maxX, maxY} from the field grid
  field: null,            // an offscreen canvas of the field, and where it goes
  showField: true,
  entities: new Map(),    // scene entity id -> entity
  drawing: [],            // outlines being clicked in a viewer (from /drawing)
  metrics: null,
  shape: "",
  sketch: [],             // the outlines of the shape being drawn here (world m)
  stroke: null,           // the stroke under the pen
  queued: [],             // outlines closed, waiting to be sent with the next ones
  pending: [],            // outlines sent, not yet answered
  timer: 0,
  paused: false,
  speed: 1,
  frames: 0,              // scene messages drawn, for tests and the curious
  dirty: true,
};
window.isoswarm = state;
// Where world point (x, y) m is on the screen (CSS px), for scripts that drive the page.
state.worldToClient = (x, y) => {
  const [px, py] = view().toPx(x, y);
  const r = canvas.getBoundingClientRect();
  return [r.left + px / devicePixelRatio, r.top + py / devicePixelRatio];
};

// ---- messages ---------------------------------------------------------------------------

function log(level, text) {
  const list = $("log");
  // A change is told to every viewer, and answered to the one that asked: show it once.
  if (list.firstChild && list.firstChild.textContent === text) return;
  const li = document.createElement("li");
  li.className = ["info", "warning", "error"][level] || "info";
  li.textContent = text;
  list.prepend(li);
  while (list.children.length > 60) list.lastChild.remove();
}

// ---- the view: world metres to canvas pixels -------------------------------------------

function extent() {
  if (state.arena) return state.arena;
  const robots = state.entities.get("robots");
  const pts = robots && robots.triangles.length ? robots.triangles[0].points : [];
  if (!pts.length) return { minX: -10, minY: -10, maxX: 10, maxY: 10 };
  let b = { minX: Infinity, minY: Infinity, maxX: -Infinity, maxY: -Infinity };
  for (const p of pts) {
    b.minX = Math.min(b.minX, p.x); b.maxX = Math.max(b.maxX, p.x);
    b.minY = Math.min(b.minY, p.y); b.maxY = Math.max(b.maxY, p.y);
  }
  return { minX: b.minX - 2, minY: b.minY - 2, maxX: b.maxX + 2, maxY: b.maxY + 2 };
}

function view() {
  const e = extent();
  const w = canvas.width, h = canvas.height, pad = 16 * devicePixelRatio;
  const scale = Math.min((w - 2 * pad) / (e.maxX - e.minX), (h - 2 * pad) / (e.maxY - e.minY));
  const cx = (e.minX + e.maxX) / 2, cy = (e.minY + e.maxY) / 2;
  return {
    scale,
    toPx: (x, y) => [w / 2 + (x - cx) * scale, h / 2 - (y - cy) * scale],
    toWorld: (px, py) => [cx + (px - w / 2) / scale, cy - (py - h / 2) / scale],
  };
}

function resize() {
  const r = canvas.getBoundingClientRect();
  const w = Math.max(1, Math.round(r.width * devicePixelRatio));
  const h = Math.max(1, Math.round(r.height * devicePixelRatio));
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
    state.dirty = true;
  }
}

// ---- the field: a diverging map centred on f = 0 (inside red, outside blue) ---------------

const STOPS = [[-1, [178, 24, 43]], [-0.5, [239, 138, 98]], [0, [247, 247, 247]],
  [0.5, [103, 169, 207]], [1, [33, 102, 172]]];
// |f| (m) at which the colour saturates.
const FIELD_RANGE = 3;

function fieldColour(f) {
  const t = Math.max(-1, Math.min(1, f / FIELD_RANGE));
  for (let i = 1; i < STOPS.length; i++) {
    if (t <= STOPS[i][0]) {
      const [t0, c0] = STOPS[i - 1], [t1, c1] = STOPS[i];
      const u = (t - t0) / (t1 - t0);
      return c0.map((c, k) => Math.round(c + u * (c1[k] - c)));
    }
  }
  return STOPS[STOPS.length - 1][1];
}

function onGrid(g) {
  const cols = g.column_count, rowStride = g.row_stride, cellStride = g.cell_stride;
  const data = g.data;
  if (!cols || !rowStride || !data.length) return;
  const rows = Math.floor(data.length / rowStride);
  const field = g.fields.find((f) => f.name === "f") || g.fields[0];
  const dv = new DataView(data.buffer, data.byteOffset, data.byteLength);
  const img = new ImageData(cols, rows);
  for (let r = 0; r < rows; r++) {
    for (let c = 0; c < cols; c++) {
      const v = dv.getFloat32(r * rowStride + c * cellStride + field.offset, true);
      const [R, G, B] = fieldColour(v);
      // Row 0 is the lowest y: the image's first row is the top.
      const k = 4 * ((rows - 1 - r) * cols + c);
      img.data[k] = R; img.data[k + 1] = G; img.data[k + 2] = B; img.data[k + 3] = 255;
    }
  }
  const off = document.createElement("canvas");
  off.width = cols;
  off.height = rows;
  off.getContext("2d").putImageData(img, 0, 0);
  const at = (g.pose && g.pose.position) || { x: 0, y: 0 };
  const x0 = at.x, y0 = at.y;
  const w = cols * g.cell_size.x, h = rows * g.cell_size.y;
  state.arena = { minX: x0, minY: y0, maxX: x0 + w, maxY: y0 + h };
  state.field = off;
  state.dirty = true;
}

// ---- drawing the frame --------------------------------------------------------------------

function rgba(c, alpha) {
  if (!c) return `rgba(80,80,80,${alpha ?? 1})`;
  return `rgba(${Math.round(c.r * 255)},${Math.round(c.g * 255)},${Math.round(c.b * 255)},${alpha ?? c.a})`;
}

function polyline(v, pts, close) {
  if (!pts.length) return;
  ctx.beginPath();
  const [x0, y0] = v.toPx(pts[0].x ?? pts[0][0], pts[0].y ?? pts[0][1]);
  ctx.moveTo(x0, y0);
  for (let i = 1; i < pts.length; i++) {
    const [x, y] = v.toPx(pts[i].x ?? pts[i][0], pts[i].y ?? pts[i][1]);
    ctx.lineTo(x, y);
  }
  if (close) ctx.closePath();
  ctx.stroke();
}

function frame() {
  requestAnimationFrame(frame);
  resize();
  if (!state.dirty) return;
  state.dirty = false;
  const v = view();
  const dpr = devicePixelRatio;
  ctx.fillStyle = getComputedStyle(document.body).backgroundColor;
  ctx.fillRect(0, 0, canvas.width, canvas.height);
  if (state.arena) {
    const a = state.arena;
    const [x0, y0] = v.toPx(a.minX, a.maxY), [x1, y1] = v.toPx(a.maxX, a.minY);
    if (state.field && state.showField) {
      ctx.imageSmoothingEnabled = true;
      ctx.drawImage(state.field, x0, y0, x1 - x0, y1 - y0);
    }
    ctx.strokeStyle = "rgba(120,120,120,0.8)";
    ctx.lineWidth = dpr;
    ctx.strokeRect(x0, y0, x1 - x0, y1 - y0);
  }
  // What was drawn here, under the contour the run fitted to it.
  ctx.lineJoin = "round";
  ctx.lineCap = "round";
  ctx.lineWidth = 4 * dpr;
  ctx.strokeStyle = "rgba(255,150,30,0.55)";
  for (const o of state.sketch) polyline(v, o, true);
  ctx.setLineDash([6 * dpr, 6 * dpr]);
  for (const o of [...state.queued, ...state.pending]) polyline(v, o, true);
  ctx.setLineDash([]);
  for (const e of state.entities.values()) {
    for (const l of e.lines) {
      ctx.strokeStyle = rgba(l.color);
      ctx.lineWidth = Math.max(1.5 * dpr, l.thickness * v.scale);
      // Types: 0 strip, 1 loop, 2 list.
      polyline(v, l.points, l.type === 1);
    }
    for (const t of e.triangles) {
      ctx.fillStyle = rgba(t.color);
      const p = t.points;
      ctx.beginPath();
      for (let i = 0; i + 2 < p.length; i += 3) {
        const [ax, ay] = v.toPx(p[i].x, p[i].y);
        const [bx, by] = v.toPx(p[i + 1].x, p[i + 1].y);
        const [cx, cy] = v.toPx(p[i + 2].x, p[i + 2].y);
        ctx.moveTo(ax, ay); ctx.lineTo(bx, by); ctx.lineTo(cx, cy); ctx.closePath();
      }
      ctx.fill();
    }
  }
  if (state.stroke) {
    ctx.strokeStyle = "rgba(255,150,30,0.95)";
    ctx.lineWidth = 3 * dpr;
    polyline(v, state.stroke, false);
  }
}

// ---- the pen ------------------------------------------------------------------------------

function eventPx(e) {
  const r = canvas.getBoundingClientRect();
  return [(e.clientX - r.left) * devicePixelRatio, (e.clientY - r.top) * devicePixelRatio];
}

canvas.addEventListener("pointerdown", (e) => {
  if (e.button !== 0) return;
  canvas.setPointerCapture(e.pointerId);
  // Another outline is on its way: the ones waiting go with it.
  clearTimeout(state.timer);
  const [px, py] = eventPx(e);
  state.stroke = [view().toWorld(px, py)];
  state.strokePx = [[px, py]];
  state.dirty = true;
});

canvas.addEventListener("pointermove", (e) => {
  if (!state.stroke) return;
  const [px, py] = eventPx(e);
  const last = state.strokePx[state.strokePx.length - 1];
  if (Math.hypot(px - last[0], py - last[1]) < 2 * devicePixelRatio) return;
  state.stroke.push(view().toWorld(px, py));
  state.strokePx.push([px, py]);
  state.dirty = true;
});

function endStroke(e) {
  const stroke = state.stroke, px = state.strokePx;
  state.stroke = null;
  state.dirty = true;
  if (!stroke) return;
  if (e.type === "pointercancel") {
    if (state.queued.length) state.timer = setTimeout(send, GATHER_MS);
    return;
  }
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const [x, y] of px) {
    minX = Math.min(minX, x); maxX = Math.max(maxX, x);
    minY = Math.min(minY, y); maxY = Math.max(maxY, y);
  }
  const size = Math.hypot(maxX - minX, maxY - minY);
  const gap = Math.hypot(px[px.length - 1][0] - px[0][0], px[px.length - 1][1] - px[0][1]);
  if (gap > Math.max(CLOSE_PX * devicePixelRatio, CLOSE_SHARE * size)) {
    const m = (gap / view().scale).toFixed(1);
    log(1, `not closed: release near where you began (the stroke ended ${m} m from its start)`);
    if (state.queued.length) state.timer = setTimeout(send, GATHER_MS);
    return;
  }
  closeStroke(stroke);
}
canvas.addEventListener("pointerup", endStroke);
canvas.addEventListener("pointercancel", endStroke);

const mm = (v) => Math.round(v * 1000) / 1000;

// Outlines closed within this long of each other (ms, pen idle) are sent as one drawing, so
// that two outlines drawn one after the other split the swarm between them at once.
const GATHER_MS = 2000;

function closeStroke(stroke) {
  state.queued.push(stroke);
  state.dirty = true;
  clearTimeout(state.timer);
  state.timer = setTimeout(send, GATHER_MS);
  log(0, "outline closed: fitting it in 2 s (draw another outline to add it)");
}

// Sends the outlines waiting, with the ones drawn before them, as the next drawing.
async function send() {
  clearTimeout(state.timer);
  const client = state.client;
  const queued = state.queued;
  if (!queued.length) return;
  if (state.pending.length) { state.timer = setTimeout(send, 200); return; }
  state.queued = [];
  if (!client) { log(2, "not connected to the run"); return; }
  const outlines = [...state.sketch, ...queued];
  const points = outlines.reduce((n, o) => n + o.length, 0);
  if (points > MAX_POINTS) {
    log(2, `a drawing of ${points} points: at most ${MAX_POINTS} (draw more slowly)`);
    state.dirty = true;
    return;
  }
  state.pending = queued;
  state.dirty = true;
  try {
    const answer = await client.call("/draw_shape", {
      outlines: outlines.map((o) => o.map(([x, y]) => [mm(x), mm(y)])),
      freehand: true,
    });
    state.sketch.push(...queued);
    log(answer.message && answer.message.includes("warning") ? 1 : 0, answer.message || "drawn");
    showSketch();
    refreshShapes();
  } catch (err) {
    log(2, `not drawn: ${err.message}`);
  } finally {
    state.pending = [];
    state.dirty = true;
  }
}

// Scripts may send an outline (world points) at once: window.isoswarm.submit(points).
function submit(stroke) {
  state.queued.push(stroke);
  return send();
}

state.submit = submit;

function showSketch() {
  const list = $("sketch");
  list.replaceChildren(...state.sketch.map((o) => {
    const li = document.createElement("li");
    li.textContent = `outline of ${o.length} points`;
    return li;
  }));
}

$("new-shape").addEventListener("click", () => {
  clearTimeout(state.timer);
  state.queued = [];
  state.sketch = [];
  showSketch();
  state.dirty = true;
  log(0, "the next outline starts a new shape");
});

$("show-field").addEventListener("change", (e) => {
  state.showField = e.target.checked;
  state.dirty = true;
});

// ---- shapes, gains, playback ---------------------------------------------------------------

async function refreshShapes() {
  if (!state.client || !state.client.services.has("/list_shapes")) return;
  try {
    const { shapes } = await state.client.call("/list_shapes", {});
    const box = $("shapes");
    box.replaceChildren(...shapes.map((name) => {
      const b = document.createElement("button");
      b.type = "button";
      b.textContent = name;
      b.dataset.shape = name;
      b.className = name === state.shape ? "current" : "";
      b.addEventListener("click", async () => {
        try {
          const a = await state.client.call("/switch_shape", { shape: name });
          state.sketch = [];
          showSketch();
          log(0, a.message);
        } catch (err) {
          log(2, err.message);
        }
      });
      return b;
    }));
  } catch (err) {
    log(2, `shapes: ${err.message}`);
  }
}

function markShape() {
  $("m-shape").textContent = state.shape || "–";
  for (const b of $("shapes").children) b.className = b.dataset.shape === state.shape ? "current" : "";
}

const parameterInputs = new Map();

function onParameters(list) {
  const box = $("parameters");
  const fresh = [];
  for (const p of list) {
    if (p.value === undefined || p.value === null) continue;
    let input = parameterInputs.get(p.name);
    if (!input) {
      const label = document.createElement("label");
      label.textContent = p.name;
      label.title = p.name;
      input = document.createElement("input");
      input.id = "p-" + p.name;
      label.htmlFor = input.id;
      if (typeof p.value === "boolean") {
        input.type = "checkbox";
        input.addEventListener("change", () => state.client.setParameter(p.name, input.checked));
      } else {
        input.type = "number";
        input.step = "any";
        input.addEventListener("change", () => {
          const v = Number(input.value);
          if (input.value === "" || !Number.isFinite(v)) {
            log(2, `${p.name}: a number is needed`);
            return;
          }
          state.client.setParameter(p.name, v);
        });
      }
      parameterInputs.set(p.name, input);
      fresh.push(label, input);
    }
    if (input.type === "checkbox") input.checked = !!p.value;
    else if (document.activeElement !== input) input.value = String(p.value);
  }
  if (fresh.length) {
    box.append(...fresh);
    state.client.watchParameters([...parameterInputs.keys()]);
  }
}

$("pause").addEventListener("click", () => {
  if (!state.client) return;
  state.paused = !state.paused;
  state.client.playback(state.paused, state.speed);
  $("pause").textContent = state.paused ? "Resume" : "Pause";
});

$("speed").addEventListener("change", (e) => {
  state.speed = Number(e.target.value);
  if (state.client) state.client.playback(state.paused, state.speed);
});

// ---- the connection -----------------------------------------------------------------------

function onMessage(topic, msg) {
  if (topic === "/scene" || topic === "/drawing") {
    for (const e of msg.entities) state.entities.set(e.id, e);
    for (const d of msg.deletions) if (d.id) state.entities.delete(d.id);
    if (topic === "/scene") state.frames += 1;
    state.dirty = true;
  } else if (topic === "/function/grid") {
    onGrid(msg);
  } else if (topic === "/metrics") {
    state.metrics = msg;
    $("m-time").textContent = `${msg.t.toFixed(1)} s`;
    $("m-robots").textContent = String(msg.robots);
    $("m-within").textContent = `${(100 * msg.fraction_within).toFixed(0)} %`;
    $("m-distance").textContent = `${msg.mean_distance.toFixed(2)} m`;
  } else if (topic === "/controller/function") {
    if (msg.name !== state.shape) {
      state.shape = msg.name;
      markShape();
      refreshShapes();
    }
  }
}

async function connect() {
  const params = new URLSearchParams(location.search);
  let url = params.get("ws");
  if (!url) {
    try {
      const config = await (await fetch("/config.json")).json();
      url = `ws://${location.hostname}:${config.ws_port}`;
    } catch (err) {
      url = `ws://${location.hostname}:8765`;
    }
  }
  const status = $("connection");
  status.textContent = "connecting…";
  status.className = "pending";
  const client = new FoxgloveClient(url, {
    onOpen: (info) => {
      state.client = client;
      status.textContent = info.name || "connected";
      status.className = "ok";
      for (const t of ["/scene", "/drawing", "/function/grid", "/metrics", "/controller/function"]) {
        client.subscribe(t);
      }
      client.getParameters();
    },
    onClose: (code, reason) => {
      if (state.client === client) {
        state.client = null;
        log(1, `the connection to the run closed (${code}${reason ? ": " + reason : ""}): reconnecting`);
      }
      status.textContent = "disconnected: retrying";
      status.className = "lost";
      setTimeout(connect, 2000);
    },
    onMessage,
    onStatus: (level, message) => log(level, message),
    onParameters,
    onServices: () => refreshShapes(),
  });
}

connect();
requestAnimationFrame(frame);
