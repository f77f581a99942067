/* ogrit-sim episode viewer: one self-contained page, Canvas 2D, no libraries.
 * The data (positions, each ego's view, each model's posteriors) is embedded by ogrit_sim.viewer.page:
 * a JSON description (#viewer-meta) and one deflate-compressed buffer of typed arrays (#viewer-data). */
"use strict";

const CLASS_NAMES = ["car", "truck_bus", "bicycle", "pedestrian", "parked"];
const COLOURS = {
  ego: "#f28e1c", car: "#2f6fdb", truck_bus: "#5b3fb5", bicycle: "#1e9e5a", pedestrian: "#0f9fb0",
  parked: "#8a8f98", hidden: "#d62728", occluded: "rgba(40, 44, 56, 0.33)", lane: "#5d6168",
  internal: "#8d9097", non_driving: "#c9cbc4", junction: "#7b7e85", building: "#8c8c8c", buildingEdge: "#e0b400",
  goal: "#d62728", trail: "#c2187a", selected: "#111"
};
const GOAL_PALETTE = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
  "#bcbd22", "#17becf"];
const RING_KINDS = ["lane", "internal", "non_driving", "junction", "building", "centre"];

function base64Bytes(b64) {
  if (typeof Uint8Array.fromBase64 === "function") return Uint8Array.fromBase64(b64);  // native where it exists
  const bin = atob(b64);
  const bytes = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) bytes[i] = bin.charCodeAt(i);
  return bytes;
}

async function loadArrays(manifest, b64) {
  const bytes = base64Bytes(b64.trim());
  const stream = new Blob([bytes]).stream().pipeThrough(new DecompressionStream("deflate"));
  const buf = await new Response(stream).arrayBuffer();
  const out = {};
  for (const [name, [type, offset, length]] of Object.entries(manifest)) {
    out[name] = new globalThis[type](buf, offset, length);
  }
  return out;
}

function lowerBound(arr, lo, hi, x) {  // first index in [lo, hi) with arr[i] >= x
  while (lo < hi) { const mid = (lo + hi) >> 1; if (arr[mid] < x) lo = mid + 1; else hi = mid; }
  return lo;
}

function fmt(x, d = 2) { return x === null || x === undefined || !isFinite(x) ? "–" : Number(x).toFixed(d); }
function fmtValue(v) { return v === null || v === undefined ? "–" : typeof v === "number" ? (Number.isInteger(v) ? String(v) : fmt(v)) : String(v); }

function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, c => ({"&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;"}[c]));
}

class Viewer {
  constructor(meta, A) {
    this.meta = meta; this.A = A;
    this.q = meta.quantum; this.hq = meta.heading_quantum; this.sq = meta.speed_quantum;
    this.nFrames = A.frame_time.length;
    this.vehicles = meta.vehicles;
    this.vIndex = new Map(this.vehicles.map((v, i) => [v, i]));
    this.egos = meta.egos;
    this.radius = meta.radius || 100;
    this.stats = {draws: 0, drawMs: [], intervals: [], lastStamp: null};
    this.canvas = document.getElementById("map");
    this.ctx = this.canvas.getContext("2d");
    this.t = A.frame_time[0]; this.frame = 0; this.playing = false; this.speed = 1;
    this.ego = this.egos.length ? this._longestEgo() : -1;
    this.selected = -1;
    this.view = null;  // {cx, cy, s}: world centre [m, relative to origin] and scale [px/m]
    this._indexViews(); this._indexPairs();
    this._rowOf = new Int32Array(this.vehicles.length).fill(-1);
    this._tracks = new Map();
    this._mapLayer = null; this._chartCache = new Map();
    this._hashTimer = null;
  }

  _longestEgo() {  // the ego with the most frames of view
    const A = this.A; let best = -1, n = -1, i = 0;
    while (i < A.view_ego.length) { let j = i; while (j < A.view_ego.length && A.view_ego[j] === A.view_ego[i]) j++; if (j - i > n) { n = j - i; best = A.view_ego[i]; } i = j; }
    return best;
  }
  // ------------------------------------------------------------------ indexes
  _indexViews() {
    const A = this.A, n = A.view_ego.length;
    this.viewsOf = new Map();  // ego vehicle index -> [first, end) of its view entries (sorted by frame)
    let i = 0;
    while (i < n) {
      const e = A.view_ego[i]; let j = i;
      while (j < n && A.view_ego[j] === e) j++;
      this.viewsOf.set(e, [i, j]); i = j;
    }
  }
  _indexPairs() {
    this.pairs = new Map();  // "model:ego:target" -> pair record
    for (const p of this.meta.pairs) this.pairs.set(`${p[0]}:${p[1]}:${p[2]}`, p);
  }
  viewEntry(ego, f) {
    const r = this.viewsOf.get(ego); if (!r) return -1;
    const k = lowerBound(this.A.view_frame, r[0], r[1], f);
    return k < r[1] && this.A.view_frame[k] === f ? k : -1;
  }
  rowsOf(f) { return [this.A.frame_start[f], this.A.frame_start[f + 1]]; }
  rowState(r) {  // position [m rel. origin], heading [rad], size [m] of row r
    const A = this.A;
    return {x: A.row_x[r] * this.q, y: A.row_y[r] * this.q, h: A.row_heading[r] * this.hq,
            l: A.row_length[r] * this.q, w: A.row_width[r] * this.q};
  }
  track(v) {  // [frame, row] of vehicle v in every frame it is in (cached)
    let tr = this._tracks.get(v);
    if (tr) return tr;
    const A = this.A, fr = [], rows = [];
    for (let f = 0; f < this.nFrames; f++) {
      for (let r = A.frame_start[f]; r < A.frame_start[f + 1]; r++) if (A.row_vehicle[r] === v) { fr.push(f); rows.push(r); break; }
    }
    tr = {frames: fr, rows: rows}; this._tracks.set(v, tr); return tr;
  }
  frameAt(t) {  // last frame with time <= t
    const T = this.A.frame_time;
    let k = lowerBound(T, 0, T.length, t + 1e-9);
    return Math.max(0, Math.min(T.length - 1, k - 1));
  }

  // ------------------------------------------------------------------ transforms
  fit() {
    const b = this.meta.map.bounds, o = this.meta.origin, W = this.canvas.clientWidth, H = this.canvas.clientHeight;
    const w = Math.max(b[2] - b[0], 1), h = Math.max(b[3] - b[1], 1);
    this.view = {cx: (b[0] + b[2]) / 2 - o[0], cy: (b[1] + b[3]) / 2 - o[1], s: 0.94 * Math.min(W / w, H / h)};
    this._mapLayer = null; this.requestDraw(); this.scheduleHash();
  }
  toScreen(x, y) {
    const v = this.view, W = this.canvas.clientWidth, H = this.canvas.clientHeight;
    return [(x - v.cx) * v.s + W / 2, -(y - v.cy) * v.s + H / 2];
  }
  toWorld(px, py) {
    const v = this.view, W = this.canvas.clientWidth, H = this.canvas.clientHeight;
    return [(px - W / 2) / v.s + v.cx, -(py - H / 2) / v.s + v.cy];
  }
  applyWorld(ctx) {  // user space = world metres (relative to origin), y up
    const v = this.view, W = this.canvas.clientWidth, H = this.canvas.clientHeight, d = this.dpr;
    ctx.setTransform(v.s * d, 0, 0, -v.s * d, (W / 2 - v.cx * v.s) * d, (H / 2 + v.cy * v.s) * d);
  }
  resize() {
    const d = this.dpr = window.devicePixelRatio || 1;
    const W = this.canvas.clientWidth, H = this.canvas.clientHeight;
    this.canvas.width = Math.max(1, Math.round(W * d)); this.canvas.height = Math.max(1, Math.round(H * d));
    this._mapLayer = null;
    if (!this.view) this.fit(); else this.requestDraw();
  }

  // ------------------------------------------------------------------ the static map layer
  _drawMapLayer() {
    const layer = document.createElement("canvas");
    layer.width = this.canvas.width; layer.height = this.canvas.height;
    const ctx = layer.getContext("2d"), A = this.A, q = this.q;
    ctx.fillStyle = "#e9ebe4"; ctx.fillRect(0, 0, layer.width, layer.height);
    this.applyWorld(ctx);
    const ring = (k, close) => {
      const a = A.map_start[k], b = A.map_start[k + 1];
      ctx.moveTo(A.map_xy[2 * a] * q, A.map_xy[2 * a + 1] * q);
      for (let i = a + 1; i < b; i++) ctx.lineTo(A.map_xy[2 * i] * q, A.map_xy[2 * i + 1] * q);
      if (close) ctx.closePath();
    };
    const fillKind = (kind, colour) => {
      const code = RING_KINDS.indexOf(kind);
      ctx.beginPath();
      for (let k = 0; k < A.map_kind.length; k++) if (A.map_kind[k] === code) ring(k, true);
      ctx.fillStyle = colour; ctx.fill("nonzero");
    };
    fillKind("non_driving", COLOURS.non_driving);
    fillKind("junction", COLOURS.junction);
    fillKind("lane", COLOURS.lane);
    fillKind("internal", COLOURS.internal);
    const px = 1 / this.view.s;  // one screen pixel in metres
    ctx.beginPath();
    const centre = RING_KINDS.indexOf("centre");
    for (let k = 0; k < A.map_kind.length; k++) if (A.map_kind[k] === centre) ring(k, false);
    ctx.strokeStyle = "rgba(255,255,255,0.75)"; ctx.lineWidth = 0.8 * px; ctx.setLineDash([3, 4]);
    ctx.stroke(); ctx.setLineDash([]);
    ctx.beginPath();
    for (let b = 0; b + 1 < A.building_start.length; b++) {
      const a = A.building_start[b], e = A.building_start[b + 1];
      ctx.moveTo(A.building_xy[2 * a] * q, A.building_xy[2 * a + 1] * q);
      for (let i = a + 1; i < e; i++) ctx.lineTo(A.building_xy[2 * i] * q, A.building_xy[2 * i + 1] * q);
      ctx.closePath();
    }
    ctx.fillStyle = COLOURS.building; ctx.fill(); ctx.strokeStyle = COLOURS.buildingEdge; ctx.lineWidth = 1.5 * px;
    ctx.stroke();
    // goals: red dots with their index and types, in screen space so the text is upright
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    ctx.font = "11px system-ui, sans-serif";
    const o = this.meta.origin;
    this.meta.map.goals.forEach((g, i) => {
      const [sx, sy] = this.toScreen(g.x - o[0], g.y - o[1]);
      ctx.beginPath(); ctx.arc(sx, sy, 4.5, 0, 2 * Math.PI); ctx.fillStyle = COLOURS.goal; ctx.fill();
      ctx.lineWidth = 1; ctx.strokeStyle = "#fff"; ctx.stroke();
      const label = `G${i}: ${g.types.join(", ")}`;
      const w = ctx.measureText(label).width;
      ctx.fillStyle = "rgba(255,255,255,0.8)"; ctx.fillRect(sx + 6, sy - 15, w + 6, 14);
      ctx.fillStyle = "#8b0000"; ctx.fillText(label, sx + 9, sy - 4);
    });
    this._mapLayer = layer;
  }

  // ------------------------------------------------------------------ one picture
  requestDraw() {
    if (this._drawPending) return;
    this._drawPending = true;
    requestAnimationFrame(stamp => { this._drawPending = false; this.draw(stamp); });
  }
  state(t) {  // the rows to draw at time t, interpolated between frames
    const f = this.frameAt(t), A = this.A, T = A.frame_time;
    const [r0, r1] = this.rowsOf(f);
    const out = [];
    let g = -1, alpha = 0;
    if (f + 1 < this.nFrames && t > T[f] + 1e-9) { g = f + 1; alpha = Math.min(1, (t - T[f]) / (T[g] - T[f])); }
    if (g >= 0) {
      const [s0, s1] = this.rowsOf(g);
      for (let r = s0; r < s1; r++) this._rowOf[A.row_vehicle[r]] = r;
    }
    for (let r = r0; r < r1; r++) {
      const s = this.rowState(r), v = A.row_vehicle[r];
      if (g >= 0 && this._rowOf[v] >= 0) {
        const n = this.rowState(this._rowOf[v]);
        let dh = n.h - s.h; dh -= 2 * Math.PI * Math.round(dh / (2 * Math.PI));
        s.x += alpha * (n.x - s.x); s.y += alpha * (n.y - s.y); s.h += alpha * dh;
      }
      s.row = r; s.v = v; s.cls = A.row_class[r]; s.k = r - r0;
      out.push(s);
    }
    if (g >= 0) { const [s0, s1] = this.rowsOf(g); for (let r = s0; r < s1; r++) this._rowOf[A.row_vehicle[r]] = -1; }
    return {frame: f, rows: out};
  }
  corners(s) {
    const c = Math.cos(s.h), n = Math.sin(s.h), hl = s.l / 2, hw = s.w / 2;
    return [[-1, -1], [1, -1], [1, 1], [-1, 1]].map(([a, b]) => [s.x + c * a * hl - n * b * hw, s.y + n * a * hl + c * b * hw]);
  }
  cornersOfRow(r) { return this.corners(this.rowState(r)); }

  draw(stamp) {
    const t0 = performance.now();
    if (stamp !== undefined && this.playing) {
      if (this.stats.lastStamp !== null) {
        const dt = stamp - this.stats.lastStamp;
        this.stats.intervals.push(dt);
        this.setTime(this.t + dt / 1000 * this.speed, false);
      }
      this.stats.lastStamp = stamp;
    }
    const ctx = this.ctx;
    if (!this._mapLayer) this._drawMapLayer();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.drawImage(this._mapLayer, 0, 0);
    const st = this.state(this.t);
    this.current = st;
    const entry = this.ego >= 0 ? this.viewEntry(this.ego, st.frame) : -1;
    const hidden = new Set();
    this.applyWorld(ctx);
    if (entry >= 0) {
      const A = this.A;
      for (let i = A.view_hidden_start[entry]; i < A.view_hidden_start[entry + 1]; i++) hidden.add(A.hidden_row[i]);
      this._drawOcclusion(ctx, st, entry);
    }
    this.hiddenRows = hidden; this.viewEntryNow = entry;
    if (this.selected >= 0) this._drawTrail(ctx, st.frame);
    const px = 1 / this.view.s;
    for (const s of st.rows) {
      const k = s.row - this.A.frame_start[st.frame];
      const isEgo = s.v === this.ego && entry >= 0;
      const colour = isEgo ? COLOURS.ego : CLASS_NAMES[s.cls] === "parked" ? COLOURS.parked
        : hidden.has(k) ? COLOURS.hidden : COLOURS[CLASS_NAMES[s.cls]];
      const c = this.corners(s);
      ctx.beginPath(); ctx.moveTo(c[0][0], c[0][1]); for (let i = 1; i < 4; i++) ctx.lineTo(c[i][0], c[i][1]); ctx.closePath();
      ctx.globalAlpha = hidden.has(k) ? 0.55 : 1; ctx.fillStyle = colour; ctx.fill(); ctx.globalAlpha = 1;
      ctx.beginPath(); ctx.moveTo(c[1][0], c[1][1]); ctx.lineTo(c[2][0], c[2][1]);  // the front edge
      ctx.strokeStyle = "rgba(255,255,255,0.9)"; ctx.lineWidth = 1.6 * px; ctx.stroke();
      if (s.v === this.selected) {
        ctx.beginPath(); ctx.moveTo(c[0][0], c[0][1]); for (let i = 1; i < 4; i++) ctx.lineTo(c[i][0], c[i][1]); ctx.closePath();
        ctx.strokeStyle = COLOURS.selected; ctx.lineWidth = 2.5 * px; ctx.stroke();
      }
    }
    ctx.setTransform(this.dpr, 0, 0, this.dpr, 0, 0);
    if (this.view.s > 3) this._drawLabels(ctx, st);
    this._updateClock(st.frame);
    this._drawPanels(st.frame);
    const ms = performance.now() - t0;
    this.stats.draws++; this.stats.drawMs.push(ms);
    if (this.stats.drawMs.length > 5000) { this.stats.drawMs.splice(0, 2500); this.stats.intervals.splice(0, 2500); }
    if (this.playing) {
      if (this.t >= this.A.frame_time[this.nFrames - 1]) this.pause(); else this.requestDraw();
    }
  }
  _drawOcclusion(ctx, st, entry) {  // the detector's shadows (beyond each chord, in its wedge) and beyond range
    // One path, one fill (nonzero): the view's rectangle (+1), the range circle reversed (-1), every shadow
    // wound like the rectangle (+1). Inside the range only the shadows are filled; outside it everything;
    // overlapping shadows are filled once. A shadow reaches 1.5 R along its rays and its middle ray (its
    // far edges then stay beyond the circle), so no clipping and no large arcs are needed.
    const A = this.A, q = this.q, R = this.radius, D = 1.5 * R;
    const egoRow = this._rowOfVehicle(st, this.ego);
    if (!egoRow) return;
    const ex = A.row_x[egoRow.row] * q, ey = A.row_y[egoRow.row] * q;  // the view's viewpoint: the frame's ego
    const f = st.frame, r0 = A.frame_start[f];
    const b = this.viewBounds();
    const x0 = Math.min(b[0], ex - D), y0 = Math.min(b[1], ey - D), x1 = Math.max(b[2], ex + D), y1 = Math.max(b[3], ey + D);
    ctx.beginPath();
    ctx.moveTo(x0, y0); ctx.lineTo(x1, y0); ctx.lineTo(x1, y1); ctx.lineTo(x0, y1); ctx.closePath();  // counter-clockwise
    ctx.moveTo(ex + R, ey); ctx.arc(ex, ey, R, 0, 2 * Math.PI, true); ctx.closePath();  // clockwise
    for (let i = A.view_shadow_start[entry]; i < A.view_shadow_start[entry + 1]; i++) {
      const o = A.shadow_obstacle[i];
      let p1, p2;
      if (o >= 0) { const c = this.cornersOfRow(r0 + o); p1 = c[A.shadow_a[i]]; p2 = c[A.shadow_b[i]]; }
      else { const s = A.building_start[-o - 1], ia = s + A.shadow_a[i], ib = s + A.shadow_b[i];
        p1 = [A.building_xy[2 * ia] * q, A.building_xy[2 * ia + 1] * q];
        p2 = [A.building_xy[2 * ib] * q, A.building_xy[2 * ib + 1] * q]; }
      if ((p1[0] - ex) * (p2[1] - ey) - (p1[1] - ey) * (p2[0] - ex) < 0) [p1, p2] = [p2, p1];
      // p2 is counter-clockwise of p1 seen from the ego; p2 -> p1 -> out -> back winds counter-clockwise
      const a1 = Math.atan2(p1[1] - ey, p1[0] - ex);
      let a2 = Math.atan2(p2[1] - ey, p2[0] - ex);
      if (a2 < a1) a2 += 2 * Math.PI;
      const am = (a1 + a2) / 2;
      ctx.moveTo(p2[0], p2[1]); ctx.lineTo(p1[0], p1[1]);
      ctx.lineTo(ex + D * Math.cos(a1), ey + D * Math.sin(a1));
      ctx.lineTo(ex + D * Math.cos(am), ey + D * Math.sin(am));
      ctx.lineTo(ex + D * Math.cos(a2), ey + D * Math.sin(a2));
      ctx.closePath();
    }
    ctx.fillStyle = COLOURS.occluded; ctx.fill("nonzero");
  }
  viewBounds() {
    const [x0, y1] = this.toWorld(0, 0), [x1, y0] = this.toWorld(this.canvas.clientWidth, this.canvas.clientHeight);
    return [x0, y0, x1, y1];
  }
  _rowOfVehicle(st, v) { for (const s of st.rows) if (s.v === v) return s; return null; }
  _drawTrail(ctx, f) {
    const tr = this.track(this.selected); if (!tr.frames.length) return;
    const A = this.A, q = this.q, px = 1 / this.view.s;
    const k = lowerBound(tr.frames, 0, tr.frames.length, f + 1);
    const line = (a, b) => {
      ctx.beginPath();
      for (let i = a; i < b; i++) { const r = tr.rows[i]; if (i === a) ctx.moveTo(A.row_x[r] * q, A.row_y[r] * q); else ctx.lineTo(A.row_x[r] * q, A.row_y[r] * q); }
    };
    line(0, k); ctx.strokeStyle = COLOURS.trail; ctx.lineWidth = 2.2 * px; ctx.stroke();
    line(Math.max(k - 1, 0), tr.frames.length); ctx.setLineDash([4 * px, 4 * px]); ctx.strokeStyle = "rgba(194,24,122,0.45)";
    ctx.lineWidth = 1.5 * px; ctx.stroke(); ctx.setLineDash([]);
  }
  _drawLabels(ctx, st) {
    ctx.font = "10px system-ui, sans-serif"; ctx.fillStyle = "#111";
    for (const s of st.rows) {
      if (CLASS_NAMES[s.cls] === "parked" && s.v !== this.selected) continue;
      const [sx, sy] = this.toScreen(s.x, s.y);
      ctx.fillText(this.vehicles[s.v], sx + 5, sy - 5);
    }
  }

  // ------------------------------------------------------------------ time
  setTime(t, redraw = true) {
    const T = this.A.frame_time;
    this.t = Math.max(T[0], Math.min(T[this.nFrames - 1], t));
    this.frame = this.frameAt(this.t);
    document.getElementById("slider").value = String(this.frame);
    if (redraw) this.requestDraw();
    this.scheduleHash();
  }
  setFrame(f) { f = Math.max(0, Math.min(this.nFrames - 1, f)); this.setTime(this.A.frame_time[f]); }
  play() {
    if (this.frame >= this.nFrames - 1) this.setFrame(0);
    this.playing = true; this.stats.lastStamp = null;
    document.getElementById("play").innerHTML = "&#10074;&#10074;"; this.requestDraw();
  }
  pause() {
    this.playing = false; this.setFrame(this.frameAt(this.t));
    document.getElementById("play").innerHTML = "&#9654;";
  }
  _updateClock(f) {
    const text = `t = ${fmt(this.t)} s  (${f + 1}/${this.nFrames})`;
    if (text !== this._clockText) { document.getElementById("clock").textContent = text; this._clockText = text; }
    if (!this.playing) document.getElementById("slider").value = String(f);
  }

  // ------------------------------------------------------------------ selection
  select(v) {
    this.selected = v; this._chartCache.clear(); this.requestDraw(); this.scheduleHash();
  }
  setEgo(v) {
    this.ego = v; document.getElementById("ego").value = String(v); this._chartCache.clear(); this.requestDraw();
    this.scheduleHash();
  }
  hit(px, py) {  // the vehicle under the screen point (or the nearest within 8 px)
    const st = this.current; if (!st) return -1;
    const [wx, wy] = this.toWorld(px, py);
    let best = -1, bestD = 8 / this.view.s;
    for (const s of st.rows) {
      const c = Math.cos(s.h), n = Math.sin(s.h), dx = wx - s.x, dy = wy - s.y;
      const lx = c * dx + n * dy, ly = -n * dx + c * dy;
      const d = Math.max(0, Math.abs(lx) - s.l / 2) + Math.max(0, Math.abs(ly) - s.w / 2);
      if (d < bestD || (d === 0 && bestD === 0)) { bestD = d; best = s.v; }
    }
    return best;
  }
  screenPosition(id) {  // for tests: where vehicle `id` is on the canvas now [CSS px], or null
    const v = this.vIndex.get(String(id)); if (v === undefined || !this.current) return null;
    const s = this._rowOfVehicle(this.current, v); if (!s) return null;
    return this.toScreen(s.x, s.y);
  }

  // ------------------------------------------------------------------ panels
  _drawPanels(f) {
    const key = `${this.selected}:${this.ego}:${f}`;
    if (key !== this._panelKey) { this._panelKey = key; this._info(f); }
    this._posteriorCharts(f);
    if (this.meta.decisions.length || this.meta.encounters.length) this._episode(f);
  }
  _info(f) {
    const m = this.meta, el = document.getElementById("info");
    const src = Object.entries(m.source || {}).map(([k, v]) => `<tr><td>${escapeHtml(k)}</td><td>${escapeHtml(Array.isArray(v) ? v.join(", ") : v)}</td></tr>`).join("");
    let sel = "<p class='muted'>Click a vehicle to see its goal posteriors.</p>";
    if (this.selected >= 0) {
      const s = this.current && this._rowOfVehicle(this.current, this.selected);
      const id = escapeHtml(this.vehicles[this.selected]);
      if (!s) sel = `<p><b>vehicle ${id}</b>: not on the map at this time</p>`;
      else {
        const k = s.row - this.A.frame_start[f];
        const state = this.selected === this.ego ? "the ego" : this.viewEntryNow < 0 ? "(no ego view)" : this.hiddenRows.has(k) ? "hidden from the ego" : "visible to the ego";
        sel = `<table><tr><td>vehicle</td><td><b>${id}</b> (${CLASS_NAMES[s.cls]}, ${fmt(s.l, 1)} &times; ${fmt(s.w, 1)} m)</td></tr>
          <tr><td>state</td><td>${state}</td></tr>
          <tr><td>speed</td><td>${fmt(this.A.row_speed[s.row] * this.sq)} m/s, ${fmt(this.A.row_acc[s.row] * this.sq)} m/s&sup2;</td></tr></table>`;
      }
    }
    el.innerHTML = `<table>${src}</table>${sel}`;
  }
  _posteriorCharts(f) {
    const box = document.getElementById("charts"), m = this.meta;
    const key = `${this.selected}:${this.ego}`;
    if (box.dataset.key !== key) {
      box.dataset.key = key; box.innerHTML = "";
      this._charts = [];
      if (!m.models.length) { box.innerHTML = "<p class='muted'>No model was given (--model M.json).</p>"; return; }
      if (this.selected < 0) { box.innerHTML = "<p class='muted'>No vehicle selected.</p>"; return; }
      if (this.selected === this.ego) { box.innerHTML = "<p class='muted'>The selected vehicle is the ego: select another to see what the ego infers about it.</p>"; return; }
      m.models.forEach((name, mi) => {
        const p = this.pairs.get(`${mi}:${this.ego}:${this.selected}`);
        const title = document.createElement("div"); title.className = "chart-title"; title.textContent = name;
        box.appendChild(title);
        if (!p) { const e = document.createElement("p"); e.className = "muted"; e.textContent = "no posterior: the ego never saw this vehicle with a goal ahead"; box.appendChild(e); return; }
        const c = document.createElement("canvas"); c.className = "chart posterior"; c.width = 340; c.height = 130;
        const lg = document.createElement("div"); lg.className = "chart-legend";
        box.appendChild(c); box.appendChild(lg);
        this._charts.push({canvas: c, legend: lg, pair: p, series: this._series(p)});
      });
    }
    for (const ch of this._charts || []) {
      drawChart(ch.canvas, {t0: this.A.frame_time[0], t1: this.A.frame_time[this.nFrames - 1], y0: 0, y1: 1,
        series: ch.series, marker: this.t, yLabel: "P(goal)", cache: this._chartCache, cacheKey: `p${ch.pair.join(",")}`});
      const now = this._valuesAt(ch.pair, f);
      const html = ch.series.map((s, j) => `<span><i class="swatch" style="background:${s.colour}"></i>${escapeHtml(s.label)} ${now[j] === null ? "–" : fmt(now[j])}</span>`).join(" ");
      if (html !== ch.legendHtml) { ch.legend.innerHTML = html; ch.legendHtml = html; }  // the DOM only when it changes
    }
  }
  _series(p) {
    const [, , , s0, ns, k0, nk] = p, A = this.A, T = A.frame_time, lv = this.meta.prob_levels, none = this.meta.no_prob;
    const gap = this.meta.posterior_period_s ? 2.5 * this.meta.posterior_period_s : Infinity;
    const out = [];
    for (let j = 0; j < nk; j++) {
      const gk = this.meta.goal_keys[A.post_key[k0 + j]];
      const colour = GOAL_PALETTE[A.post_key[k0 + j] % GOAL_PALETTE.length];  // one colour per (goal, type), every chart
      const t = [], y = [];
      for (let i = 0; i < ns; i++) {
        const v = A.post_prob[(s0 + i) * nk + j];
        const ti = T[A.post_frame[s0 + i]];
        if (t.length && ti - t[t.length - 1] > gap) { t.push(NaN); y.push(NaN); }
        if (v === none) { t.push(NaN); y.push(NaN); continue; }
        t.push(ti); y.push(v / lv);
      }
      out.push({colour, t, y, label: gk.goal === null ? `${gk.type} (${fmt(gk.x, 0)}, ${fmt(gk.y, 0)})` : `G${gk.goal} ${gk.type}`});
    }
    return out;
  }
  _valuesAt(p, f) {  // the pair's probabilities of its last sample at or before frame f (null: none)
    const [, , , s0, ns, , nk] = p, A = this.A;
    const i = lowerBound(A.post_frame, s0, s0 + ns, f + 1) - 1;
    const gap = this.meta.posterior_period_s ? 2.5 * this.meta.posterior_period_s : Infinity;
    if (i < s0 || this.A.frame_time[f] - this.A.frame_time[A.post_frame[i]] > gap) return new Array(nk).fill(null);
    const out = [];
    for (let j = 0; j < nk; j++) { const v = A.post_prob[i * nk + j]; out.push(v === this.meta.no_prob ? null : v / this.meta.prob_levels); }
    return out;
  }
  _episode(f) {
    const m = this.meta, sec = document.getElementById("episode");
    sec.hidden = false;
    const D = m.decisions;
    if (!this._episodeSeries) {
      const t = D.map(d => d.t), acc = D.map(d => d.acceleration), v = D.map(d => d.speed);
      this._episodeSeries = [{colour: "#2f6fdb", t, y: acc, label: "action [m/s²]"}, {colour: "#888", t, y: v.map(x => x / 5), label: "speed / 5 [m/s]"}];
      const ttc = [], pet = [];
      for (const e of m.encounters) {
        if (e.ttc !== null && e.ttc !== undefined) ttc.push({t0: e.begin, t1: e.end, y: e.ttc, foe: e.foe});
        if (e.pet !== null && e.pet !== undefined) pet.push({t0: e.begin, t1: e.end, y: e.pet, foe: e.foe});
      }
      const stepTtc = D.filter(d => d.ttc !== undefined);
      this._ssm = {ttc, pet, step: stepTtc.length ? [{colour: "#d62728", t: stepTtc.map(d => d.t), y: stepTtc.map(d => d.ttc), label: "TTC"}] : []};
      const s = m.summary || {};
      document.getElementById("summary").innerHTML = "<table>" + Object.entries(s).filter(([, v]) => v === null || typeof v !== "object")
        .map(([k, v]) => `<tr><td>${escapeHtml(k.replace(/_/g, " "))}</td><td>${escapeHtml(fmtValue(v))}</td></tr>`).join("") + "</table>";
      const th = m.ssm_thresholds || {};
      const how = m.encounters.length ? "SUMO's SSM device, per encounter" : stepTtc.length ? "the environment's time to collision, per decision" : "no measure in this episode";
      document.getElementById("ssm-legend").innerHTML = `<span class="muted">${how}</span><br><span><i class="swatch" style="background:#d62728"></i>TTC [s]${th.ttc ? ` (unsafe &lt; ${th.ttc})` : ""}</span><span><i class="swatch" style="background:#9467bd"></i>PET [s]${th.pet ? ` (unsafe &lt; ${th.pet})` : ""}</span>`;
    }
    const T = this.A.frame_time, t0 = T[0], t1 = T[this.nFrames - 1];
    let k = -1; for (let i = 0; i < D.length && D[i].t <= this.t + 1e-9; i++) k = i;
    const d = k >= 0 ? D[k] : null;
    const html = d ? `<table><tr><td>action</td><td><b>${fmt(d.acceleration)} m/s&sup2;</b> (${escapeHtml(d.action)}) at t = ${fmt(d.t)} s</td></tr>
      <tr><td>reason</td><td>${escapeHtml(d.reason)}</td></tr><tr><td>speed</td><td>${fmt(d.speed)} m/s</td></tr></table>` : "<p class='muted'>no decision yet</p>";
    if (html !== this._decisionHtml) { document.getElementById("decision").innerHTML = html; this._decisionHtml = html; }
    drawChart(document.getElementById("action-chart"), {t0, t1, y0: -8, y1: 3, series: this._episodeSeries, marker: this.t,
      yLabel: "m/s²", hlines: [{y: 0, colour: "#bbb"}], cache: this._chartCache, cacheKey: "actions"});
    const th = m.ssm_thresholds || {};
    drawChart(document.getElementById("ssm-chart"), {t0, t1, y0: 0, y1: 4, spans: [
      ...this._ssm.ttc.map(s => ({...s, colour: "#d62728"})), ...this._ssm.pet.map(s => ({...s, colour: "#9467bd"}))],
      series: this._ssm.step, marker: this.t, yLabel: "s", hlines: [th.ttc ? {y: th.ttc, colour: "#d62728", dash: true} : null, th.pet ? {y: th.pet, colour: "#9467bd", dash: true} : null].filter(Boolean),
      cache: this._chartCache, cacheKey: "ssm"});
  }

  // ------------------------------------------------------------------ the address (time, ego, selection, view)
  scheduleHash() {
    if (this._hashTimer) return;
    this._hashTimer = setTimeout(() => { this._hashTimer = null; this.writeHash(); }, this.playing ? 500 : 80);
  }
  writeHash() {
    const v = this.view, p = new URLSearchParams();
    p.set("t", fmt(this.t, 2));
    if (this.ego >= 0) p.set("ego", this.vehicles[this.ego]);
    if (this.selected >= 0) p.set("sel", this.vehicles[this.selected]);
    if (v) p.set("view", `${fmt(v.cx, 1)},${fmt(v.cy, 1)},${fmt(v.s, 3)}`);
    const h = "#" + p.toString();
    if (location.hash !== h) history.replaceState(null, "", h);
    this._lastHash = h;
  }
  readHash() {
    if (!location.hash || location.hash === this._lastHash) return;
    const p = new URLSearchParams(location.hash.slice(1));
    if (p.has("view")) { const [cx, cy, s] = p.get("view").split(",").map(Number); if ([cx, cy, s].every(isFinite) && s > 0) { this.view = {cx, cy, s}; this._mapLayer = null; } }
    if (p.has("ego") && this.egos.includes(p.get("ego"))) this.setEgo(this.vIndex.get(p.get("ego")));
    if (p.has("sel")) { const v = this.vIndex.get(p.get("sel")); if (v !== undefined) this.select(v); }
    if (p.has("t") && isFinite(Number(p.get("t")))) this.setTime(Number(p.get("t")));
    this.requestDraw();
  }

  // ------------------------------------------------------------------ controls
  start() {
    const $ = id => document.getElementById(id), m = this.meta;
    document.title = `${m.title} – ogrit-sim view`;
    $("title").textContent = m.title; $("title").title = m.title;
    const slider = $("slider"); slider.max = String(this.nFrames - 1);
    slider.addEventListener("input", () => { if (this.playing) this.pause(); this.setFrame(Number(slider.value)); });
    $("play").addEventListener("click", () => this.playing ? this.pause() : this.play());
    $("prev").addEventListener("click", () => { this.pause(); this.setFrame(this.frame - 1); });
    $("next").addEventListener("click", () => { this.pause(); this.setFrame(this.frame + 1); });
    $("speed").addEventListener("change", e => { this.speed = Number(e.target.value); });
    $("fit").addEventListener("click", () => this.fit());
    const egoSel = $("ego");
    egoSel.innerHTML = this.egos.map(e => `<option value="${this.vIndex.get(e)}">${escapeHtml(e)}</option>`).join("");
    if (!this.egos.length) $("ego-box").hidden = true;
    egoSel.addEventListener("change", () => this.setEgo(Number(egoSel.value)));
    this._legend();
    this._pointer();
    window.addEventListener("keydown", e => this._key(e));
    window.addEventListener("resize", () => this.resize());
    window.addEventListener("hashchange", () => this.readHash());
    this.resize();
    this.readHash();
    $("status").textContent = "";
    this.ready = true;
    document.body.dataset.ready = "1";
  }
  _legend() {
    const items = [["ego", COLOURS.ego], ["car", COLOURS.car], ["truck / bus", COLOURS.truck_bus], ["bicycle", COLOURS.bicycle],
      ["pedestrian", COLOURS.pedestrian], ["hidden from the ego", COLOURS.hidden], ["parked", COLOURS.parked],
      ["occluded from the ego", COLOURS.occluded], ["building", COLOURS.building], ["goal", COLOURS.goal]];
    document.getElementById("legend").innerHTML = items.map(([n, c]) => `<span><i class="swatch" style="background:${c}"></i>${n}</span>`).join("");
  }
  _key(e) {
    if (e.target && e.target.tagName === "BUTTON" && (e.key === " " || e.key === "Enter")) return;  // the button's own
    if (e.target && (e.target.tagName === "SELECT" || e.target.tagName === "INPUT") && e.key !== " " && e.target.type !== "range") return;
    const step = e.shiftKey ? Math.max(1, Math.round(1 / this._frameDt())) : 1;
    switch (e.key) {
      case " ": this.playing ? this.pause() : this.play(); break;
      case "ArrowRight": this.pause(); this.setFrame(this.frame + step); break;
      case "ArrowLeft": this.pause(); this.setFrame(this.frame - step); break;
      case "Home": this.pause(); this.setFrame(0); break;
      case "End": this.pause(); this.setFrame(this.nFrames - 1); break;
      case "+": case "=": this.zoom(1.25); break;
      case "-": this.zoom(0.8); break;
      case "f": this.fit(); break;
      case "e": if (this.egos.length) { const i = this.egos.indexOf(this.vehicles[this.ego]); this.setEgo(this.vIndex.get(this.egos[(i + 1) % this.egos.length])); } break;
      case "Escape": this.select(-1); break;
      default: return;
    }
    e.preventDefault();
  }
  _frameDt() { const T = this.A.frame_time; return this.nFrames > 1 ? (T[this.nFrames - 1] - T[0]) / (this.nFrames - 1) : 1; }
  zoom(k, px, py) {
    const W = this.canvas.clientWidth, H = this.canvas.clientHeight;
    if (px === undefined) { px = W / 2; py = H / 2; }
    const [wx, wy] = this.toWorld(px, py);
    this.view.s = Math.max(0.05, Math.min(200, this.view.s * k));
    const [nx, ny] = this.toWorld(px, py);
    this.view.cx += wx - nx; this.view.cy += wy - ny;
    this._mapLayer = null; this.requestDraw(); this.scheduleHash();
  }
  _pointer() {
    const c = this.canvas;
    let down = null;
    c.addEventListener("wheel", e => { e.preventDefault(); const r = c.getBoundingClientRect(); this.zoom(Math.exp(-e.deltaY * 0.0015), e.clientX - r.left, e.clientY - r.top); }, {passive: false});
    c.addEventListener("pointerdown", e => { down = {x: e.clientX, y: e.clientY, cx: this.view.cx, cy: this.view.cy, moved: false}; c.setPointerCapture(e.pointerId); });
    c.addEventListener("pointermove", e => {
      if (!down) return;
      const dx = e.clientX - down.x, dy = e.clientY - down.y;
      if (!down.moved && Math.hypot(dx, dy) < 4) return;
      down.moved = true; c.classList.add("dragging");
      this.view.cx = down.cx - dx / this.view.s; this.view.cy = down.cy + dy / this.view.s;
      this._mapLayer = null; this.requestDraw(); this.scheduleHash();
    });
    c.addEventListener("pointerup", e => {
      if (down && !down.moved) { const r = c.getBoundingClientRect(); this.select(this.hit(e.clientX - r.left, e.clientY - r.top)); }
      down = null; c.classList.remove("dragging");
    });
  }
}

function drawChart(canvas, o) {  // time series (lines, NaN breaks them), spans (t0..t1 at y), a marker at time o.marker
  const ctx = canvas.getContext("2d"), W = canvas.width, H = canvas.height, L = 34, R = 6, Tp = 14, B = 16;
  const X = t => L + (t - o.t0) / Math.max(o.t1 - o.t0, 1e-9) * (W - L - R);
  const Y = y => Tp + (1 - (Math.min(Math.max(y, o.y0), o.y1) - o.y0) / (o.y1 - o.y0)) * (H - Tp - B);
  let bg = o.cache && o.cache.get(o.cacheKey);
  if (!bg) {
    bg = document.createElement("canvas"); bg.width = W; bg.height = H;
    const g = bg.getContext("2d");
    g.fillStyle = "#fff"; g.fillRect(0, 0, W, H);
    g.strokeStyle = "#e3e5ea"; g.lineWidth = 1; g.font = "10px system-ui, sans-serif"; g.fillStyle = "#778";
    for (let k = 0; k <= 4; k++) { const y = o.y0 + (o.y1 - o.y0) * k / 4, py = Math.round(Y(y)) + 0.5; g.beginPath(); g.moveTo(L, py); g.lineTo(W - R, py); g.stroke(); g.fillText(fmt(y, Math.abs(o.y1 - o.y0) < 5 ? 2 : 0), 2, py + 3); }
    const span = o.t1 - o.t0, stepT = [1, 2, 5, 10, 20, 30, 60, 120, 300, 600].find(s => span / s <= 8) || 1200;
    for (let t = Math.ceil(o.t0 / stepT) * stepT; t <= o.t1; t += stepT) { const px = Math.round(X(t)) + 0.5; g.beginPath(); g.moveTo(px, Tp); g.lineTo(px, H - B); g.stroke(); g.fillText(`${t}`, px - 6, H - 4); }
    g.fillText(o.yLabel || "", L, 10);
    for (const h of o.hlines || []) { g.strokeStyle = h.colour; g.setLineDash(h.dash ? [4, 3] : []); g.beginPath(); g.moveTo(L, Y(h.y)); g.lineTo(W - R, Y(h.y)); g.stroke(); g.setLineDash([]); }
    for (const s of o.spans || []) { g.strokeStyle = s.colour; g.lineWidth = 3; g.beginPath(); g.moveTo(X(s.t0), Y(s.y)); g.lineTo(Math.max(X(s.t1), X(s.t0) + 2), Y(s.y)); g.stroke(); }
    g.lineWidth = 1.6;
    for (const s of o.series) {
      g.strokeStyle = s.colour; g.beginPath(); let pen = false;
      for (let i = 0; i < s.t.length; i++) {
        if (!isFinite(s.y[i]) || !isFinite(s.t[i])) { pen = false; continue; }
        if (!pen) { g.moveTo(X(s.t[i]), Y(s.y[i])); pen = true; if (i + 1 >= s.t.length || !isFinite(s.y[i + 1])) g.lineTo(X(s.t[i]) + 1.5, Y(s.y[i])); } else g.lineTo(X(s.t[i]), Y(s.y[i]));
      }
      g.stroke();
    }
    if (o.cache) o.cache.set(o.cacheKey, bg);
  }
  ctx.drawImage(bg, 0, 0);
  const mx = Math.round(X(o.marker)) + 0.5;
  ctx.strokeStyle = "#111"; ctx.lineWidth = 1; ctx.beginPath(); ctx.moveTo(mx, Tp); ctx.lineTo(mx, H - B); ctx.stroke();
}

(async function main() {
  const status = document.getElementById("status");
  try {
    const timing = {script: performance.now()};  // [ms] since navigation start, per phase
    const meta = JSON.parse(document.getElementById("viewer-meta").textContent);
    timing.meta = performance.now();
    const arrays = await loadArrays(meta.arrays, document.getElementById("viewer-data").textContent);
    timing.data = performance.now();
    const viewer = new Viewer(meta, arrays);
    window.ogritViewer = viewer;
    viewer.timing = timing;
    viewer.start();
    timing.ready = performance.now();
  } catch (err) {
    status.textContent = `cannot show this view: ${err && err.message ? err.message : err}`;
    status.classList.add("error");
    console.error(err);
  }
})();
