// The plan editor's page: plain JavaScript on a canvas; every number that matters (validation,
// interpolation, triangulation, simulation, saving) comes from the server, which uses the
// project's own code (plans, offline.simulate, offline.build_plans).
"use strict";
(function () {
  const $ = (id) => document.getElementById(id);
  const FIELDS = ["x", "y", "accel", "body_dir", "ball_dir"];
  const D2R = Math.PI / 180;
  const BODY_LEN = 1.3, BALL_LEN = 0.9;            // arrow lengths, metres
  const PITCH = { hl: 52.5, hw: 34.0 };

  const S = {
    doc: null, cell: 0, blend: false, obstacle: [0, 0], selected: null, mode: "select",
    undo: [], redo: [], dirty: false, view: null, error: null, blendNodes: null,
    starts: [], play: null, replay: null, frame: 0, playing: false, lastTick: 0,
    xf: { cx: 0, cy: 0, scale: 30 }, drag: null, inflight: false, pending: false,
    viewSeq: 0, waiters: [], stats: { redraws: [] }, job: null, source: null,
    openSeq: 0,
  };

  // ------------------------------------------------------------------ server
  async function api(method, path, body) {
    const opt = { method, headers: {} };
    if (body !== undefined) {
      opt.headers["Content-Type"] = "application/json";
      opt.body = JSON.stringify(body);
    }
    const r = await fetch(path, opt);
    let data;
    try { data = await r.json(); } catch (e) { data = { error: `${r.status} ${r.statusText}` }; }
    if (!r.ok) { const err = new Error(data.error || r.statusText); err.data = data; err.status = r.status; throw err; }
    return data;
  }
  function status(text, isError) {
    const el = $("status");
    el.textContent = text;
    el.classList.toggle("error", !!isError);
  }

  // ------------------------------------------------------------------ document access
  const isLib = () => S.doc && S.doc.kind === "library";
  function nNodes() { return isLib() ? S.doc.positions.length : S.doc.nodes.length; }
  function node(i) {
    if (!isLib()) return S.doc.nodes[i];
    if (S.blend && S.blendNodes) return S.blendNodes[i];
    const p = S.doc.positions[i], v = S.doc.cells[S.cell].values[i];
    return [p[0], p[1], v[0], v[1], v[2]];
  }
  function setNode(i, row) {
    if (!isLib()) { S.doc.nodes[i] = row.slice(); return; }
    S.doc.positions[i] = [row[0], row[1]];
    S.doc.cells[S.cell].values[i] = [row[2], row[3], row[4]];
  }
  function editable() { return !(isLib() && S.blend); }
  function snapshot() {
    S.undo.push(JSON.stringify(S.doc));
    if (S.undo.length > 300) S.undo.shift();
    S.redo = [];
    S.dirty = true;
  }
  function undo() {
    if (!S.undo.length) return;
    S.redo.push(JSON.stringify(S.doc));
    S.doc = JSON.parse(S.undo.pop());
    cells.fill(S.doc);
    afterEdit();
  }
  function redo() {
    if (!S.redo.length) return;
    S.undo.push(JSON.stringify(S.doc));
    S.doc = JSON.parse(S.redo.pop());
    cells.fill(S.doc);
    afterEdit();
  }
  function afterEdit() {
    S.dirty = true;
    if (S.selected !== null && S.selected >= nNodes()) S.selected = null;
    refreshView();
    updatePanel();
    updateToolbar();
    draw();
  }
  function viewBody() {
    const b = { document: S.doc };
    if (isLib()) { b.cell = S.cell; if (S.blend) { b.blend = true; b.obstacle = S.obstacle; } }
    return b;
  }

  // ------------------------------------------------------------------ a library's cells (cells.js)
  const cells = window.LibraryCells(api, () => S.doc, () => updateToolbar());
  async function needAll(what) {
    if (!cells.missing().length) return true;
    status(`${what}: reading the library's cells…`);
    try { await cells.all(); return true; } catch (e) { status(`${what}: ${e.message}`, true); return false; }
  }
  function loadRest() {    // once the page shows the document: the other cells, in the background
    const seq = S.openSeq;
    if (!cells.missing().length || location.hash.includes("nocellload")) return;   // (tests: on request only)
    cells.all().then(() => {
      if (seq !== S.openSeq) return;
      S.stats.allCellsMs = performance.now();
      updateToolbar();
    }, (e) => { if (seq === S.openSeq) status(e.message, true); });
  }

  // ------------------------------------------------------------------ the view (server)
  // One request in flight; edits made meanwhile are folded into the next one.
  function refreshView() {
    const t0 = performance.now();
    const seq = ++S.viewSeq;
    return new Promise((resolve) => {
      S.waiters.push({ seq, t0, resolve });
      if (S.inflight) { S.pending = true; return; }
      sendView();
    });
  }
  async function sendView() {
    S.inflight = true; S.pending = false;
    const seq = S.viewSeq;
    let res;
    try { res = await api("POST", "/api/view", viewBody()); }
    catch (e) { res = { ok: false, error: { message: e.message } }; }
    S.inflight = false;
    if (S.pending) { sendView(); return; }
    if (res.ok) {
      S.view = res; S.error = null;
      S.blendNodes = res.nodes || null;
    } else {
      S.error = res.error;
      if (S.error && S.error.node !== null && S.error.node !== undefined && S.error.node < nNodes()) S.selected = S.error.node;
    }
    draw();
    updatePanel();
    updateToolbar();
    const now = performance.now();
    const done = S.waiters.filter((w) => w.seq <= seq);
    S.waiters = S.waiters.filter((w) => w.seq > seq);
    for (const w of done) { const ms = now - w.t0; S.stats.redraws.push(ms); w.resolve(ms); }
  }

  // ------------------------------------------------------------------ transforms
  const canvas = $("plan");
  const ctx = canvas.getContext("2d");
  function resize() {
    const r = canvas.parentElement.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(200, Math.floor(r.width * dpr));
    canvas.height = Math.max(200, Math.floor(r.height * dpr));
    draw();
  }
  function fit() {
    if (viewMode() === "field") {
      S.xf = { cx: 0, cy: 0, scale: Math.min(canvas.width / 112, canvas.height / 75) };
      return;
    }
    let x0 = -1, x1 = 1, y0 = -1, y1 = 1;
    for (let i = 0; i < nNodes(); i++) {
      const n = node(i);
      x0 = Math.min(x0, n[0]); x1 = Math.max(x1, n[0]); y0 = Math.min(y0, n[1]); y1 = Math.max(y1, n[1]);
    }
    const w = x1 - x0 + 5, h = y1 - y0 + 5;
    S.xf = { cx: (x0 + x1) / 2, cy: (y0 + y1) / 2, scale: Math.min(canvas.width / w, canvas.height / h) };
  }
  function toScreen(x, y) {
    return [canvas.width / 2 + (x - S.xf.cx) * S.xf.scale, canvas.height / 2 - (y - S.xf.cy) * S.xf.scale];
  }
  function toWorld(px, py) {
    return [S.xf.cx + (px - canvas.width / 2) / S.xf.scale, S.xf.cy - (py - canvas.height / 2) / S.xf.scale];
  }
  function eventPx(ev) {
    const r = canvas.getBoundingClientRect();
    return [(ev.clientX - r.left) * canvas.width / r.width, (ev.clientY - r.top) * canvas.height / r.height];
  }
  function viewMode() { return $("view").value; }

  // ------------------------------------------------------------------ colours
  const VIRIDIS = [[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]];
  function accelColour(a, alpha) {
    if (typeof a !== "number" || !isFinite(a)) return `rgba(200,0,0,${alpha || 1})`;
    const t = Math.min(1, Math.max(0, a)) * (VIRIDIS.length - 1);
    const i = Math.min(VIRIDIS.length - 2, Math.floor(t)), f = t - i;
    const c = VIRIDIS[i].map((v, k) => Math.round(v + f * (VIRIDIS[i + 1][k] - v)));
    return `rgba(${c[0]},${c[1]},${c[2]},${alpha === undefined ? 1 : alpha})`;
  }
  function drawColorbar() {
    const cb = $("colorbar"), c = cb.getContext("2d");
    c.clearRect(0, 0, cb.width, cb.height);
    for (let x = 0; x < cb.width - 20; x++) { c.fillStyle = accelColour(x / (cb.width - 21)); c.fillRect(x + 10, 2, 1, 14); }
    c.fillStyle = "#333"; c.font = "11px sans-serif";
    for (const v of [0, 0.25, 0.5, 0.75, 1]) {
      const x = 10 + v * (cb.width - 21);
      c.fillRect(x, 16, 1, 3);
      c.fillText(String(v), v === 1 ? x - 8 : x - 3, 30);
    }
    c.fillText("accel: fraction of the maximum dash acceleration", 10, 44);
  }

  // ------------------------------------------------------------------ drawing
  function arrow(c, x0, y0, x1, y1, colour, width, dashed, head) {
    c.strokeStyle = colour; c.fillStyle = colour; c.lineWidth = width;
    c.setLineDash(dashed ? [4, 3] : []);
    c.beginPath(); c.moveTo(x0, y0); c.lineTo(x1, y1); c.stroke();
    c.setLineDash([]);
    const a = Math.atan2(y1 - y0, x1 - x0), h = head;
    c.beginPath(); c.moveTo(x1, y1);
    c.lineTo(x1 - h * Math.cos(a - 0.45), y1 - h * Math.sin(a - 0.45));
    c.lineTo(x1 - h * Math.cos(a + 0.45), y1 - h * Math.sin(a + 0.45));
    c.closePath(); c.fill();
  }
  function tips(n) {
    const b = n[3] * D2R, bb = (n[3] + n[4]) * D2R;
    return {
      body: [n[0] + BODY_LEN * Math.cos(b), n[1] + BODY_LEN * Math.sin(b)],
      ball: [n[0] + BALL_LEN * Math.cos(bb), n[1] + BALL_LEN * Math.sin(bb)],
    };
  }
  function drawGrid() {
    const [wx0, wy1] = toWorld(0, 0), [wx1, wy0] = toWorld(canvas.width, canvas.height);
    const step = S.xf.scale > 25 ? 1 : S.xf.scale > 8 ? 5 : 10;
    ctx.lineWidth = 1; ctx.strokeStyle = "#eee";
    ctx.font = `${Math.round(11 * (window.devicePixelRatio || 1))}px sans-serif`;
    ctx.fillStyle = "#888";
    for (let x = Math.ceil(wx0 / step) * step; x <= wx1; x += step) {
      const [px] = toScreen(x, 0);
      ctx.strokeStyle = x === 0 ? "#ccc" : "#eee";
      ctx.beginPath(); ctx.moveTo(px, 0); ctx.lineTo(px, canvas.height); ctx.stroke();
      if (x % (step * 2) === 0) ctx.fillText(`${x} m`, px + 2, canvas.height - 4);
    }
    for (let y = Math.ceil(wy0 / step) * step; y <= wy1; y += step) {
      const [, py] = toScreen(0, y);
      ctx.strokeStyle = y === 0 ? "#ccc" : "#eee";
      ctx.beginPath(); ctx.moveTo(0, py); ctx.lineTo(canvas.width, py); ctx.stroke();
      if (y % (step * 2) === 0) ctx.fillText(`${y} m`, 2, py - 2);
    }
  }
  function drawPlan() {
    drawGrid();
    const v = S.view;
    const px = S.xf.scale;
    const dim = S.error ? 0.35 : 1;
    // interpolated field
    const kind = $("fieldkind").value;
    if (v && kind !== "off") {
      const f = v.field, L = 0.7 * f.spacing * px;
      for (let k = 0; k < f.accel.length; k++) {
        const a = (kind === "body" ? f.body_dir[k] : f.body_dir[k] + f.ball_dir[k]) * D2R;
        const [sx, sy] = toScreen(f.x0 + (k % f.nx) * f.spacing, f.y0 + Math.floor(k / f.nx) * f.spacing);
        const dx = 0.5 * L * Math.cos(a), dy = -0.5 * L * Math.sin(a);
        arrow(ctx, sx - dx, sy - dy, sx + dx, sy + dy, accelColour(f.accel[k], 0.55 * dim), 1.2, false, Math.max(3, L * 0.3));
      }
    }
    // triangulation
    if (v && $("showtri").checked && !S.error) {
      ctx.strokeStyle = "rgba(120,120,120,0.45)"; ctx.lineWidth = 1;
      ctx.beginPath();
      for (const t of v.triangles) {
        if (t[0] >= nNodes() || t[1] >= nNodes() || t[2] >= nNodes()) continue;
        const a = toScreen(node(t[0])[0], node(t[0])[1]), b = toScreen(node(t[1])[0], node(t[1])[1]),
          c = toScreen(node(t[2])[0], node(t[2])[1]);
        ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.lineTo(c[0], c[1]); ctx.closePath();
      }
      ctx.stroke();
    }
    // obstacle
    const [ox, oy] = toScreen(0, 0);
    ctx.fillStyle = "#c02020"; ctx.beginPath(); ctx.arc(ox, oy, Math.max(5, 0.35 * px), 0, 2 * Math.PI); ctx.fill();
    ctx.fillStyle = "#c02020"; ctx.font = `${Math.round(12 * (window.devicePixelRatio || 1))}px sans-serif`;
    ctx.fillText("obstacle", ox + 8, oy + 16);
    arrow(ctx, ox + 0.6 * px, oy - 0.9 * px, ox + 2.6 * px, oy - 0.9 * px, "#c02020", 1.5, false, 7);
    ctx.fillText("+x to goal", ox + 2.8 * px, oy - 0.8 * px);
    // nodes
    const errNode = S.error ? S.error.node : null;
    for (let i = 0; i < nNodes(); i++) {
      const n = node(i);
      if (typeof n[0] !== "number" || typeof n[1] !== "number") continue;
      const [sx, sy] = toScreen(n[0], n[1]);
      const t = tips(n);
      if (typeof n[3] === "number") {
        const [bx, by] = toScreen(t.body[0], t.body[1]);
        arrow(ctx, sx, sy, bx, by, "#222", 1.6, false, 7);
        if (typeof n[4] === "number") {
          const [cx, cy] = toScreen(t.ball[0], t.ball[1]);
          arrow(ctx, sx, sy, cx, cy, "#e07b00", 1.6, true, 6);
        }
      }
      ctx.fillStyle = accelColour(n[2]); ctx.strokeStyle = "#000"; ctx.lineWidth = 1;
      ctx.beginPath(); ctx.arc(sx, sy, 5, 0, 2 * Math.PI); ctx.fill(); ctx.stroke();
      if (i === S.selected) { ctx.strokeStyle = "#06f"; ctx.lineWidth = 2.5; ctx.beginPath(); ctx.arc(sx, sy, 9, 0, 2 * Math.PI); ctx.stroke(); }
      if (i === errNode) { ctx.strokeStyle = "#e00"; ctx.lineWidth = 2.5; ctx.beginPath(); ctx.arc(sx, sy, 12, 0, 2 * Math.PI); ctx.stroke(); }
    }
    // starts
    const starts = S.starts;
    for (const s of starts) {
      const [sx, sy] = toScreen(s.x, s.y);
      ctx.fillStyle = "#1f5fbf"; ctx.beginPath();
      ctx.moveTo(sx + 8, sy); ctx.lineTo(sx - 5, sy - 6); ctx.lineTo(sx - 5, sy + 6); ctx.closePath(); ctx.fill();
    }
    if (S.play && S.anim === "play") drawPlay();
    if (S.error) {
      ctx.fillStyle = "#b00"; ctx.font = `${Math.round(13 * (window.devicePixelRatio || 1))}px sans-serif`;
      ctx.fillText("invalid: " + S.error.message, 10, 20);
    }
  }
  function trail(points, upto, colour, width, map) {
    ctx.strokeStyle = colour; ctx.lineWidth = width; ctx.beginPath();
    let started = false;
    for (let k = 0; k <= Math.min(upto, points.length - 1); k++) {
      const p = points[k]; if (!p || p[0] === null) continue;
      const [sx, sy] = map(p[0], p[1]);
      if (!started) { ctx.moveTo(sx, sy); started = true; } else ctx.lineTo(sx, sy);
    }
    ctx.stroke();
  }
  function dot(p, colour, r, map) {
    if (!p || p[0] === null) return;
    const [sx, sy] = map(p[0], p[1]);
    ctx.fillStyle = colour; ctx.beginPath(); ctx.arc(sx, sy, r, 0, 2 * Math.PI); ctx.fill();
  }
  function drawPlay() {
    const f = S.frame;
    for (const r of S.play.rollouts) {
      const k = Math.min(f, r.self.length - 1);
      trail(r.self, f, "rgba(31,95,191,0.8)", 2, toScreen);
      trail(r.ball, f, "rgba(224,123,0,0.9)", 1.3, toScreen);
      trail(r.defender, f, "rgba(192,32,32,0.8)", 2, toScreen);
      dot(r.self[k], "#1f5fbf", 5, toScreen); dot(r.ball[k], "#e07b00", 3.5, toScreen); dot(r.defender[k], "#c02020", 5, toScreen);
      if (f >= r.cycles) {
        const [sx, sy] = toScreen(r.ball[k][0], r.ball[k][1]);
        ctx.fillStyle = r.outcome === "success" ? "#171" : r.outcome === "lost" ? "#b00" : "#875";
        ctx.font = `bold ${Math.round(12 * (window.devicePixelRatio || 1))}px sans-serif`;
        ctx.fillText(r.outcome + (r.cause ? ` (${r.cause})` : ""), sx + 6, sy - 6);
      }
    }
  }
  function drawPitch(c, map, scale) {
    c.fillStyle = "#3a7d44";
    const [x0, y0] = map(-PITCH.hl - 3, PITCH.hw + 3), [x1, y1] = map(PITCH.hl + 3, -PITCH.hw - 3);
    c.fillRect(x0, y0, x1 - x0, y1 - y0);
    c.strokeStyle = "#fff"; c.lineWidth = 1.2;
    const [a0, b0] = map(-PITCH.hl, PITCH.hw), [a1, b1] = map(PITCH.hl, -PITCH.hw);
    c.strokeRect(a0, b0, a1 - a0, b1 - b0);
    const [m0, m1] = map(0, PITCH.hw), [, m2] = map(0, -PITCH.hw);
    c.beginPath(); c.moveTo(m0, m1); c.lineTo(m0, m2); c.stroke();
    const [cx, cy] = map(0, 0); c.beginPath(); c.arc(cx, cy, 9.15 * scale, 0, 2 * Math.PI); c.stroke();
    for (const s of [-1, 1]) {
      const [p0, q0] = map(s * PITCH.hl, 20.16), [p1, q1] = map(s * (PITCH.hl - 16.5), -20.16);
      c.strokeRect(Math.min(p0, p1), q0, Math.abs(p1 - p0), q1 - q0);
    }
  }
  function drawFieldView() {
    ctx.fillStyle = "#2e6a37"; ctx.fillRect(0, 0, canvas.width, canvas.height);
    drawPitch(ctx, toScreen, S.xf.scale);
    if (isLib()) for (const c of S.doc.cells) dot(c.obstacle, "rgba(255,255,255,0.6)", 3, toScreen);
    if (S.replay && S.anim === "replay") {
      const fr = S.replay.frames, f = Math.min(S.frame, fr.length - 1);
      const pick = (key) => fr.map((x) => x[key]);
      trail(pick("self"), f, "#4f8fff", 2, toScreen);
      trail(pick("ball"), f, "#ffb040", 1.3, toScreen);
      trail(pick("obstacle"), f, "#ff5050", 2, toScreen);
      dot(fr[f].self, "#4f8fff", 5, toScreen); dot(fr[f].ball, "#ffb040", 3.5, toScreen); dot(fr[f].obstacle, "#ff5050", 5, toScreen);
      if (fr[f].body !== null && fr[f].self) {
        const a = fr[f].body * D2R, [sx, sy] = toScreen(fr[f].self[0], fr[f].self[1]);
        arrow(ctx, sx, sy, sx + 16 * Math.cos(a), sy - 16 * Math.sin(a), "#fff", 1.5, false, 5);
      }
      ctx.fillStyle = "#fff"; ctx.font = `${Math.round(13 * (window.devicePixelRatio || 1))}px sans-serif`;
      ctx.fillText(`${S.replay.name}  cycle ${fr[f].cycle}  ${fr[f].play_mode}  ${fr[f].action}`, 10, 20);
    } else if (S.play && S.anim === "play") {
      ctx.fillStyle = "#fff"; ctx.fillText("PLAY draws in the plan frame (View: plan frame)", 10, 20);
    }
  }
  function draw() {
    if (!S.doc) return;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (viewMode() === "field") drawFieldView(); else drawPlan();
    drawMiniField();
  }

  // ------------------------------------------------------------------ the library's field map
  const fcan = $("field"), fctx = fcan.getContext("2d");
  const fscale = () => fcan.width / 112;
  const fmap = (x, y) => [fcan.width / 2 + x * fscale(), fcan.height / 2 - y * fscale()];
  const funmap = (px, py) => [(px - fcan.width / 2) / fscale(), -(py - fcan.height / 2) / fscale()];
  function drawMiniField() {
    if (!isLib()) return;
    fctx.clearRect(0, 0, fcan.width, fcan.height);
    drawPitch(fctx, fmap, fscale());
    S.doc.cells.forEach((c, i) => {
      const [x, y] = fmap(c.obstacle[0], c.obstacle[1]);
      fctx.fillStyle = i === S.cell ? "#ffe14d" : "#fff";
      fctx.beginPath(); fctx.arc(x, y, i === S.cell ? 5 : 3.5, 0, 2 * Math.PI); fctx.fill();
    });
    const [ox, oy] = fmap(S.obstacle[0], S.obstacle[1]);
    fctx.strokeStyle = "#c02020"; fctx.lineWidth = 2.5;
    fctx.beginPath(); fctx.arc(ox, oy, 7, 0, 2 * Math.PI); fctx.stroke();
  }
  let fdrag = false;
  fcan.addEventListener("mousedown", (ev) => {
    const r = fcan.getBoundingClientRect();
    const [x, y] = funmap((ev.clientX - r.left) * fcan.width / r.width, (ev.clientY - r.top) * fcan.height / r.height);
    let best = -1, bd = 4;
    S.doc.cells.forEach((c, i) => { const d = Math.hypot(c.obstacle[0] - x, c.obstacle[1] - y); if (d < bd) { bd = d; best = i; } });
    if (best >= 0 && !S.blend) { selectCell(best); return; }
    fdrag = true; setObstacle(x, y);
  });
  window.addEventListener("mousemove", (ev) => {
    if (!fdrag) return;
    const r = fcan.getBoundingClientRect();
    const [x, y] = funmap((ev.clientX - r.left) * fcan.width / r.width, (ev.clientY - r.top) * fcan.height / r.height);
    setObstacle(x, y);
  });
  window.addEventListener("mouseup", () => { fdrag = false; });
  function setObstacle(x, y) {
    S.obstacle = [Math.round(Math.max(-52.5, Math.min(52.5, x)) * 10) / 10, Math.round(Math.max(-34, Math.min(34, y)) * 10) / 10];
    $("obx").value = S.obstacle[0]; $("oby").value = S.obstacle[1];
    if (S.blend) refreshView();
    draw();
  }
  async function selectCell(i) {
    if (isLib() && !S.doc.cells[i].values) {
      status(`reading cell ${i}…`);
      try { await cells.fetch([i]); } catch (e) { status(e.message, true); $("cell").value = String(S.cell); return; }
      status(`cell ${i}`);
    }
    S.cell = i; $("cell").value = String(i);
    S.obstacle = S.doc.cells[i].obstacle.slice();
    $("obx").value = S.obstacle[0]; $("oby").value = S.obstacle[1];
    S.play = null; updatePanel(); draw();
    return refreshView();
  }

  // ------------------------------------------------------------------ mouse on the plan
  function hit(px, py) {
    const order = [];
    if (S.selected !== null) order.push(S.selected);
    for (let i = 0; i < nNodes(); i++) if (i !== S.selected) order.push(i);
    for (const i of order) {
      const n = node(i), t = tips(n);
      for (const which of ["body", "ball"]) {
        const [tx, ty] = toScreen(t[which][0], t[which][1]);
        if (Math.hypot(tx - px, ty - py) <= 7) return { i, what: which };
      }
    }
    for (const i of order) {
      const n = node(i), [sx, sy] = toScreen(n[0], n[1]);
      if (Math.hypot(sx - px, sy - py) <= 7) return { i, what: "node" };
    }
    return null;
  }
  const clampAngle = (a) => Math.max(-90, Math.min(90, a));
  const wrap180 = (a) => ((a + 540) % 360) - 180;
  const r4 = (v) => Math.round(v * 1e4) / 1e4;
  canvas.addEventListener("mousedown", async (ev) => {
    if (!S.doc || viewMode() !== "plan") return;
    const [px, py] = eventPx(ev), [wx, wy] = toWorld(px, py);
    const h = hit(px, py);
    if (S.mode === "start") {
      S.starts.push({ x: r4(wx), y: r4(wy), speed: 0.2 }); updateStarts(); draw(); return;
    }
    if (h) {
      S.selected = h.i; updatePanel();
      if (editable()) S.drag = { ...h, snap: false };
      draw(); return;
    }
    if (S.mode === "insert" && editable()) { await insertAt(wx, wy); return; }
    S.drag = { what: "pan", px, py, cx: S.xf.cx, cy: S.xf.cy };
  });
  canvas.addEventListener("mousemove", (ev) => {
    if (!S.doc) return;
    const [px, py] = eventPx(ev), [wx, wy] = toWorld(px, py);
    $("coords").textContent = `x ${wx.toFixed(2)} m, y ${wy.toFixed(2)} m`;
    const d = S.drag;
    if (!d) return;
    if (d.what === "pan") {
      S.xf.cx = d.cx - (px - d.px) / S.xf.scale; S.xf.cy = d.cy + (py - d.py) / S.xf.scale; draw(); return;
    }
    if (!d.snap) { snapshot(); d.snap = true; }
    const n = node(d.i).slice();
    if (d.what === "node") { n[0] = r4(wx); n[1] = r4(wy); }
    else if (d.what === "body") n[3] = r4(clampAngle(Math.atan2(wy - n[1], wx - n[0]) / D2R));
    else n[4] = r4(clampAngle(wrap180(Math.atan2(wy - n[1], wx - n[0]) / D2R - n[3])));
    setNode(d.i, n);
    updatePanel(); draw(); refreshView(); updateToolbar();
  });
  window.addEventListener("mouseup", () => { S.drag = null; });
  canvas.addEventListener("wheel", (ev) => {
    ev.preventDefault();
    const [px, py] = eventPx(ev), [wx, wy] = toWorld(px, py);
    S.xf.scale *= ev.deltaY < 0 ? 1.15 : 1 / 1.15;
    const [nx, ny] = toWorld(px, py);
    S.xf.cx += wx - nx; S.xf.cy += wy - ny; draw();
  }, { passive: false });

  async function insertAt(x, y) {
    x = r4(x); y = r4(y);
    if (isLib() && !(await needAll("insert"))) return;
    let vals;
    try {
      const body = viewBody(); body.points = [[x, y]];
      if (isLib()) body.all_cells = true;
      vals = (await api("POST", "/api/query", body)).values;
    } catch (e) { status("insert: " + e.message, true); return; }
    snapshot();
    if (isLib()) {
      S.doc.positions.push([x, y]);
      S.doc.cells.forEach((c, k) => c.values.push(vals[k].slice()));
    } else S.doc.nodes.push([x, y, vals[0][0], vals[0][1], vals[0][2]]);
    S.selected = nNodes() - 1;
    status(`inserted node ${S.selected} at (${x}, ${y}), values from the interpolation there`);
    afterEdit();
  }
  async function deleteSelected() {
    if (S.selected === null || !editable()) return;
    if (isLib() && !(await needAll("delete"))) return;
    snapshot();
    const i = S.selected;
    if (isLib()) { S.doc.positions.splice(i, 1); S.doc.cells.forEach((c) => c.values.splice(i, 1)); }
    else S.doc.nodes.splice(i, 1);
    S.selected = null;
    status(`deleted node ${i}`);
    afterEdit();
  }

  // ------------------------------------------------------------------ node panel
  function updatePanel() {
    const i = S.selected;
    $("nodeidx").textContent = i === null ? "— (click a node)" : String(i) + (editable() ? "" : " (blend: read-only)");
    const n = i === null ? null : node(i);
    FIELDS.forEach((f, k) => {
      const el = $("f-" + f);
      if (document.activeElement !== el) el.value = n ? String(n[k]) : "";
      el.disabled = n === null || !editable();
      const bad = S.error && S.error.node === i && S.error.field === f;
      el.classList.toggle("bad", !!bad);
      $("e-" + f).textContent = bad ? S.error.message : "";
    });
    const generic = S.error && !(S.error.node === i && FIELDS.includes(S.error.field));
    $("docerror").textContent = generic ? S.error.message : "";
  }
  function fieldChanged(ev) {
    const i = S.selected;
    if (i === null || !editable()) return;
    const k = FIELDS.indexOf(ev.target.dataset.field);
    const text = ev.target.value.trim();
    if (text === "") { updatePanel(); return; }                // an emptied field changes nothing
    const num = Number(text);
    const value = text !== "" && isFinite(num) ? num : text;   // not a number: the server says so
    const n = node(i).slice();
    if (n[k] === value) return;
    snapshot();
    n[k] = value; setNode(i, n);
    afterEdit();
  }
  FIELDS.forEach((f) => {
    const el = $("f-" + f);
    el.addEventListener("change", fieldChanged);
    el.addEventListener("keydown", (ev) => { if (ev.key === "Enter") el.blur(); });
  });

  // ------------------------------------------------------------------ toolbar
  function updateToolbar() {
    if (!S.doc) return;
    const unread = cells.missing().length;
    $("docname").textContent = S.doc.name + (isLib() ? ` (library, ${S.doc.cells.length} cells${unread ? ` (${unread} not read yet)` : ""}, ${nNodes()} nodes)` : ` (plan, ${nNodes()} nodes)`);
    $("dirty").textContent = S.dirty ? " ● unsaved" : "";
    $("undo").disabled = !S.undo.length; $("redo").disabled = !S.redo.length;
    $("save").disabled = !!S.error; $("saveasbtn").disabled = !!S.error;
    $("delete").disabled = S.selected === null || !editable();
    document.title = (S.dirty ? "* " : "") + S.doc.name + " — plan editor";
  }
  async function save(name, overwrite) {
    if (!(await needAll("not saved"))) return;
    try {
      const r = await api("POST", "/api/save", { document: S.doc, name, overwrite });
      S.doc.name = r.name; S.dirty = false;
      status(`saved ${r.name} (${r.bytes} bytes, sha256 ${r.sha256.slice(0, 12)}…)`);
      updateToolbar(); loadFiles();
    } catch (e) {
      if (e.status === 409 && confirm(e.message + "\nReplace it?")) return save(name, true);
      status("not saved: " + e.message, true);
    }
  }
  $("save").addEventListener("click", () => save(S.doc.name, true));
  $("saveasbtn").addEventListener("click", () => {
    const name = $("saveas").value.trim();
    if (!name) { status("type a file name (in the same folder) to save as", true); return; }
    save(name, false);
  });
  $("undo").addEventListener("click", undo);
  $("redo").addEventListener("click", redo);
  $("delete").addEventListener("click", deleteSelected);
  document.querySelectorAll("input[name=mode]").forEach((el) => el.addEventListener("change", () => { S.mode = el.value; }));
  $("view").addEventListener("change", () => { fit(); draw(); });
  $("fieldkind").addEventListener("change", draw);
  $("showtri").addEventListener("change", draw);
  $("cell").addEventListener("change", () => selectCell(Number($("cell").value)));
  $("blend").addEventListener("change", () => setBlend($("blend").checked));
  async function setBlend(on) {
    if (on && !(await needAll("blend"))) { $("blend").checked = false; return; }
    S.blend = on; $("blend").checked = on; S.play = null;
    updatePanel(); updateToolbar();
    return refreshView();
  }
  for (const id of ["obx", "oby"]) $(id).addEventListener("change", () => setObstacle(Number($("obx").value) || 0, Number($("oby").value) || 0));
  document.addEventListener("keydown", (ev) => {
    if (ev.target.tagName === "INPUT" || ev.target.tagName === "SELECT") return;
    if ((ev.ctrlKey || ev.metaKey) && ev.key.toLowerCase() === "z") { ev.preventDefault(); ev.shiftKey ? redo() : undo(); }
    else if ((ev.ctrlKey || ev.metaKey) && ev.key.toLowerCase() === "y") { ev.preventDefault(); redo(); }
    else if (ev.key === "Delete" || ev.key === "Backspace") deleteSelected();
    else if (ev.key === " ") { ev.preventDefault(); S.playing ? pause() : resume(); }
  });
  window.addEventListener("beforeunload", (ev) => { if (S.dirty) { ev.preventDefault(); ev.returnValue = ""; } });

  async function loadFiles() {
    const f = await api("GET", "/api/files");
    const sel = $("files"); sel.textContent = "";
    const head = document.createElement("option"); head.textContent = "open…"; head.value = ""; sel.appendChild(head);
    for (const p of f.plans) { const o = document.createElement("option"); o.value = p; o.textContent = p; sel.appendChild(o); }
    const tr = $("traces"); tr.textContent = "";
    for (const p of f.traces) { const o = document.createElement("option"); o.value = p; o.textContent = p; tr.appendChild(o); }
    if (!f.traces.length) { const o = document.createElement("option"); o.textContent = "(no .jsonl in the folder)"; o.value = ""; tr.appendChild(o); }
  }
  $("files").addEventListener("change", async () => {
    const name = $("files").value;
    if (!name) return;
    if (S.dirty && !confirm("Discard the unsaved changes?")) { $("files").value = ""; return; }
    await openDoc(name);
    loadRest();
  });

  // ------------------------------------------------------------------ PLAY and replay
  function updateStarts() {
    $("nstarts").textContent = S.starts.length ? `${S.starts.length} clicked start(s)` : "paper's 8 starts";
  }
  $("paper").addEventListener("click", () => {
    S.starts = [];
    for (const y of [-3, -1, 1, 3]) for (const v of [0.2, 0.4]) S.starts.push({ x: -12, y, speed: v });
    updateStarts(); draw();
  });
  $("clearstarts").addEventListener("click", () => { S.starts = []; updateStarts(); draw(); });
  async function runPlay() {
    const body = viewBody();
    body.starts = S.starts.length ? S.starts : "paper";
    body.defender = $("defender").value;
    body.obstacle = isLib() && !S.blend ? S.doc.cells[S.cell].obstacle : S.obstacle;
    status("playing…");
    const t0 = performance.now();
    try {
      S.play = await api("POST", "/api/play", body);
    } catch (e) { status("play: " + e.message, true); return null; }
    S.stats.playMs = performance.now() - t0;
    S.anim = "play"; S.frame = 0;
    const maxc = Math.max(...S.play.rollouts.map((r) => r.cycles));
    $("frame").max = String(maxc);
    if ($("view").value !== "plan") { $("view").value = "plan"; fit(); }
    const el = $("outcomes"); el.textContent = "";
    const sum = document.createElement("div"); sum.id = "outcome-summary";
    sum.textContent = `${S.play.successes} of ${S.play.rollouts.length} succeeded (simulated in ${S.play.ms} ms, defender ${S.play.defender})`;
    el.appendChild(sum);
    S.play.rollouts.forEach((r, k) => {
      const d = document.createElement("div"); d.className = r.outcome;
      d.textContent = `#${k} start (${r.start.x.toFixed(1)}, ${r.start.y.toFixed(1)}) ${r.start.speed} m/cycle: ${r.outcome}${r.cause ? " (" + r.cause + ")" : ""} after ${r.cycles} cycles, ball +${r.progress.toFixed(1)} m`;
      el.appendChild(d);
    });
    status(`PLAY: ${sum.textContent}`);
    resume();
    return S.play;
  }
  $("play").addEventListener("click", runPlay);
  function animMax() {
    if (S.anim === "replay" && S.replay) return S.replay.frames.length - 1;
    if (S.anim === "play" && S.play) return Math.max(...S.play.rollouts.map((r) => r.cycles));
    return 0;
  }
  function setFrame(f) {
    S.frame = Math.max(0, Math.min(animMax(), f));
    $("frame").value = String(S.frame);
    $("framelabel").textContent = `cycle ${S.frame} / ${animMax()}`;
    draw();
  }
  function tick(ts) {
    if (!S.playing) return;
    const dt = 1000 / Number($("speed").value);
    if (ts - S.lastTick >= dt) {
      S.lastTick = ts;
      if (S.frame >= animMax()) { S.playing = false; setFrame(S.frame); return; }
      setFrame(S.frame + 1);
    }
    requestAnimationFrame(tick);
  }
  function resume() { if (!S.anim) return; if (S.frame >= animMax()) S.frame = 0; S.playing = true; requestAnimationFrame(tick); }
  function pause() { S.playing = false; }
  $("pause").addEventListener("click", pause);
  $("step").addEventListener("click", () => { pause(); setFrame(S.frame + 1); });
  $("stepback").addEventListener("click", () => { pause(); setFrame(S.frame - 1); });
  $("frame").addEventListener("input", () => { pause(); setFrame(Number($("frame").value)); });
  function startReplay(data) {
    S.replay = data; S.anim = "replay"; S.frame = 0;
    $("frame").max = String(data.frames.length - 1);
    $("view").value = "field"; fit();
    status(`replay ${data.name}: ${data.frames.length} cycles (field frame)`);
    resume();
  }
  $("replay").addEventListener("click", async () => {
    const name = $("traces").value;
    if (!name) { status("no trace chosen: put a python -m agent --trace file (.jsonl) in the folder, or pick a file below", true); return; }
    try { startReplay(await api("GET", "/api/replay?name=" + encodeURIComponent(name))); }
    catch (e) { status("replay: " + e.message, true); }
  });
  $("tracefile").addEventListener("change", async () => {
    const f = $("tracefile").files[0];
    if (!f) return;
    try { startReplay(await api("POST", "/api/replay", { name: f.name, text: await f.text() })); }
    catch (e) { status("replay: " + e.message, true); }
  });

  // ------------------------------------------------------------------ EVOLVE
  async function evolve() {
    const body = viewBody();
    body.generations = Number($("gens").value); body.population = Number($("pop").value);
    body.fitness = $("fitness").value;
    body.obstacle = isLib() && !S.blend ? S.doc.cells[S.cell].obstacle : S.obstacle;
    if (isLib() && S.blend) { status("EVOLVE works on one cell: untick the blend", true); return; }
    let r;
    try { r = await api("POST", "/api/evolve", body); } catch (e) { status("evolve: " + e.message, true); return; }
    const cell = S.cell, docName = S.doc.name, kind = S.doc.kind;
    S.job = r.job;
    $("evprogress").value = 0; $("evstatus").textContent = "starting…";
    status(`EVOLVE ${r.job}: ${r.spec.generations} generations, ${r.spec.fitness || "mixed"} fitness, obstacle (${r.spec.obstacle})`);
    const es = new EventSource(`/api/evolve/${r.job}/events`);
    S.source = es;
    es.onmessage = (m) => {
      const e = JSON.parse(m.data);
      if (e.generation !== undefined && e.total) {
        $("evprogress").value = e.generation / e.total;
        $("evstatus").textContent = `generation ${e.generation}/${e.total}` + (typeof e.best === "number" ? `, best ${e.best.toFixed(4)}` : "") + ` (${e.elapsed} s)`;
      }
      if (e.error) { $("evstatus").textContent = e.error; status("evolve: " + e.error, true); }
      if (e.done) applyEvolved(e, cell, docName, kind);
    };
    es.addEventListener("end", () => { es.close(); S.source = null; S.job = null; });
    es.onerror = () => { es.close(); S.source = null; };
  }
  function applyEvolved(e, cell, docName, kind) {
    if (!S.doc || S.doc.name !== docName || S.doc.kind !== kind) { status("evolve finished for another document; not applied", true); return; }
    snapshot();
    const info = { best_fitness: e.best_fitness, seed_fitness: e.seed_fitness };
    if (isLib()) {
      S.doc.cells[cell].values = e.values.map((v) => v.slice());
      S.doc.cells[cell].metadata = Object.assign({}, S.doc.cells[cell].metadata, { cell }, info);
    } else {
      S.doc.nodes = S.doc.nodes.map((n, i) => [n[0], n[1], e.values[i][0], e.values[i][1], e.values[i][2]]);
      S.doc.metadata = Object.assign({}, S.doc.metadata, { evolved: Object.assign({ generations: e.total, generator: "offline.build_plans (editor EVOLVE)" }, info) });
    }
    status(`EVOLVE done in ${e.seconds.toFixed(1)} s: best fitness ${e.best_fitness.toFixed(4)} (seed ${e.seed_fitness.toFixed(4)}); the result is open (unsaved, Undo returns to the plan before)`);
    S.stats.evolved = e;
    afterEdit();
  }
  $("evolve").addEventListener("click", evolve);
  $("stopevolve").addEventListener("click", async () => {
    if (!S.job) return;
    try { await api("POST", `/api/evolve/${S.job}/stop`, {}); } catch (e) { status(e.message, true); }
  });

  // ------------------------------------------------------------------ opening
  async function openDoc(name) {
    let r;
    try { r = await api("GET", "/api/open?lazy=1" + (name ? "&name=" + encodeURIComponent(name) : "")); }
    catch (e) { status("cannot open: " + e.message, true); throw e; }
    S.doc = r.document; S.undo = []; S.redo = []; S.dirty = false; S.selected = null;
    S.openSeq++; cells.opened(r.cells_token);
    S.stats.lazyCells = cells.missing().length;
    S.cell = 0; S.blend = false; S.play = null; S.anim = null; S.view = null; S.error = null;
    $("blend").checked = false;
    $("libpanel").hidden = !isLib();
    if (isLib()) {
      const sel = $("cell"); sel.textContent = "";
      S.doc.cells.forEach((c, i) => { const o = document.createElement("option"); o.value = String(i); o.textContent = `${i}: (${c.obstacle[0]}, ${c.obstacle[1]})`; sel.appendChild(o); });
      S.obstacle = S.doc.cells[0].obstacle.slice();
    } else S.obstacle = [0, 0];
    $("obx").value = S.obstacle[0]; $("oby").value = S.obstacle[1];
    $("view").value = "plan";
    fit();
    await refreshView();
    updatePanel(); updateToolbar();
    status(`opened ${S.doc.name}${r.new ? " (new file: the seed plan; written on Save)" : ""}`);
    $("files").value = "";
  }
  async function init() {
    drawColorbar();
    const infoP = api("GET", "/api/info").then((info) => {     // in parallel with the opening
      const sel = $("defender");
      for (const [k, v] of Object.entries(info.defenders)) { const o = document.createElement("option"); o.value = k; o.textContent = k; o.title = v; sel.appendChild(o); }
    });
    window.addEventListener("resize", resize);
    const r = canvas.parentElement.getBoundingClientRect();
    const dpr = window.devicePixelRatio || 1;
    canvas.width = Math.max(200, Math.floor(r.width * dpr)); canvas.height = Math.max(200, Math.floor(r.height * dpr));
    await Promise.all([infoP, openDoc(null), loadFiles()]);
    document.body.dataset.ready = "1";
    S.stats.readyMs = performance.now();
    loadRest();
  }

  // for tests and the benchmark
  window.editor = {
    state: S, toScreen, toWorld,
    clientPoint(x, y) {   // CSS pixel offset in the canvas of a plan-frame point
      const [px, py] = toScreen(x, y), r = canvas.getBoundingClientRect();
      return [px * r.width / canvas.width, py * r.height / canvas.height];
    },
    async moveNode(i, x, y) { snapshot(); const n = node(i).slice(); n[0] = x; n[1] = y; setNode(i, n); draw(); return refreshView(); },
    play: runPlay, undo, redo, selectCell, setObstacle, setBlend, cells, save,
    ready: null,
  };
  window.editor.ready = init().catch((e) => { status("cannot start: " + e.message, true); });
})();
