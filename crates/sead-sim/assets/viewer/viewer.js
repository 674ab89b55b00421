// sead mission viewer: draws one report.json (embedded in the page) on three canvases.
//
// Layers: #layer-threats (area, km grid, threats), #layer-paths (flown paths, targets,
// rendezvous points with attack arrows, starts), #layer-markers (the UAVs at the current
// time, the hovered or selected item). Only the marker layer is redrawn while the mission
// plays; the two others only when the view changes (resize, zoom, pan, selection).
//
// World frame: metres, x east, y north, headings counter-clockwise from +x. Screen: CSS
// pixels, y down. screen_x = offset_x + px_per_m * x_m, screen_y = offset_y - px_per_m * y_m,
// in client (viewport) coordinates as transform() returns them.
//
// Test hook, window.seadViewer:
//   pathCount()                  UAV paths drawn by the last paths-layer render
//   pieceCount()                 segments and arcs drawn by it
//   threatCount()                threats drawn by the last threats-layer render
//   uavIds()                     the UAV ids, scenario order
//   endTime()                    the latest arrival, seconds (the slider's maximum)
//   time()                       the current time, seconds
//   setTime(t)                   moves the slider to t seconds and redraws the markers
//   positionAt(uavId, t)         {x_m, y_m, heading_rad}: where the page puts the UAV at t
//   markerScreenPosition(uavId)  {x, y}: client pixels where its marker was last drawn
//   transform()                  {px_per_m, offset_x, offset_y} (see above)
//   stats()                      timings: static renders, marker frames, rAF intervals
//   hitTest(clientX, clientY)    what hovering there shows: {kind, id} or null
(function () {
  "use strict";

  const report = JSON.parse(document.getElementById("sead-report").textContent);
  const style = JSON.parse(document.getElementById("sead-viewer-style").textContent);
  const scenario = report.scenario.scenario;
  const THREAT_FILL = "rgba(232, 76, 61, 0.30)";
  const THREAT_STROKE = "#c0392b";
  const TAU = 2 * Math.PI;

  // ---- flights: position at a time, as crate::trajectory::sample_flight computes it ----

  const flights = report.uavs.map(function (u, i) {
    const starts = [];
    let total = 0;
    for (const p of u.path) {
      starts.push(total);
      total += p.length_m;
    }
    return { uav: u, index: i, colour: style.uav_colours[i] || "#333", starts: starts, total_m: total };
  });
  const flightById = new Map(flights.map(function (f) { return [f.uav.uav_id, f]; }));
  const endTime = flights.reduce(function (m, f) { return Math.max(m, f.uav.arrival_s); }, 0);

  // Metres flown by time t: the speed profile integrated from 0 to t, t clamped to the
  // arrival (a single section gives t * speed, the very product the Rust code forms).
  function distanceAt(f, t) {
    const tc = Math.min(Math.max(t, 0), f.uav.arrival_s);
    let s = 0;
    for (const sec of f.uav.speed_profile) {
      if (tc <= sec.from_s) break;
      s += (Math.min(tc, sec.to_s) - sec.from_s) * sec.speed_mps;
    }
    return s;
  }

  function speedAt(f, t) {
    const prof = f.uav.speed_profile;
    for (const sec of prof) if (t < sec.to_s) return sec.speed_mps;
    return prof.length ? prof[prof.length - 1].speed_mps : 0;
  }

  // The last piece whose start is not past s_m (the Rust cursor walk, by bisection).
  function pieceIndexAt(f, s) {
    let lo = 0;
    let hi = f.starts.length - 1;
    while (lo < hi) {
      const mid = (lo + hi + 1) >> 1;
      if (f.starts[mid] <= s) lo = mid; else hi = mid - 1;
    }
    return lo;
  }

  function clamp01(v) { return v < 0 ? 0 : v > 1 ? 1 : v; }

  // sead_geom::Primitive::pose_at: clamped to the piece.
  function poseOnPiece(p, ds) {
    if (p.kind === "segment") {
      const dx = p.end.x_m - p.start.x_m;
      const dy = p.end.y_m - p.start.y_m;
      const len = Math.sqrt(dx * dx + dy * dy);
      const h = Math.atan2(dy, dx);
      if (len <= 0) return { x_m: p.start.x_m, y_m: p.start.y_m, heading_rad: h };
      const k = clamp01(ds / len);
      return { x_m: p.start.x_m + dx * k, y_m: p.start.y_m + dy * k, heading_rad: h };
    }
    const len = p.radius_m * Math.abs(p.sweep_rad);
    const frac = len > 0 ? clamp01(ds / len) : 0;
    const a = p.start_angle_rad + p.sweep_rad * frac;
    return {
      x_m: p.center.x_m + Math.cos(a) * p.radius_m,
      y_m: p.center.y_m + Math.sin(a) * p.radius_m,
      heading_rad: p.sweep_rad >= 0 ? a + Math.PI / 2 : a - Math.PI / 2,
    };
  }

  function poseAt(f, t) {
    if (f.uav.path.length === 0) {
      return { x_m: f.uav.start.x_m, y_m: f.uav.start.y_m, heading_rad: f.uav.start.heading_rad };
    }
    const s = distanceAt(f, t);
    const i = pieceIndexAt(f, s);
    return poseOnPiece(f.uav.path[i], s - f.starts[i]);
  }

  // ---- threats: true shapes, bounding boxes, containment ----

  const threats = (scenario.threats || []).map(function (spec, i) {
    const t = { index: i, spec: spec };
    if (spec.Circle) {
      const c = spec.Circle;
      t.kind = "circle";
      t.cx = c.center_m[0]; t.cy = c.center_m[1];
      t.r = c.radius_m;
      t.box = [t.cx - t.r, t.cy - t.r, t.cx + t.r, t.cy + t.r];
    } else if (spec.Ellipse) {
      const e = spec.Ellipse;
      t.kind = "ellipse";
      t.cx = e.center_m[0]; t.cy = e.center_m[1];
      t.a = e.semi_minor_m * e.axis_ratio; t.b = e.semi_minor_m; t.az = e.azimuth_rad;
      const c = Math.cos(t.az), s = Math.sin(t.az);
      const hx = Math.sqrt(t.a * t.a * c * c + t.b * t.b * s * s);
      const hy = Math.sqrt(t.a * t.a * s * s + t.b * t.b * c * c);
      t.box = [t.cx - hx, t.cy - hy, t.cx + hx, t.cy + hy];
    } else {
      let verts;
      if (spec.Triangle) {
        // sead_geom: vertices at azimuth + k * 2 pi / 3, side / sqrt(3) from the centroid.
        const tr = spec.Triangle;
        const R = tr.side_m / Math.sqrt(3);
        verts = [0, 1, 2].map(function (k) {
          const a = tr.azimuth_rad + k * TAU / 3;
          return [tr.center_m[0] + Math.cos(a) * R, tr.center_m[1] + Math.sin(a) * R];
        });
        t.kind = "triangle";
      } else {
        verts = spec.Polygon.vertices_m.map(function (v) { return [v[0], v[1]]; });
        t.kind = "polygon";
      }
      t.verts = verts;
      let x0 = Infinity, y0 = Infinity, x1 = -Infinity, y1 = -Infinity, sx = 0, sy = 0;
      for (const v of verts) {
        x0 = Math.min(x0, v[0]); y0 = Math.min(y0, v[1]);
        x1 = Math.max(x1, v[0]); y1 = Math.max(y1, v[1]);
        sx += v[0]; sy += v[1];
      }
      t.cx = sx / verts.length; t.cy = sy / verts.length;
      t.box = [x0, y0, x1, y1];
    }
    return t;
  });

  function threatContains(t, x, y) {
    if (x < t.box[0] || x > t.box[2] || y < t.box[1] || y > t.box[3]) return false;
    if (t.kind === "circle") return (x - t.cx) ** 2 + (y - t.cy) ** 2 <= t.r * t.r;
    if (t.kind === "ellipse") {
      const c = Math.cos(t.az), s = Math.sin(t.az);
      const u = (x - t.cx) * c + (y - t.cy) * s;
      const v = -(x - t.cx) * s + (y - t.cy) * c;
      return (u / t.a) ** 2 + (v / t.b) ** 2 <= 1;
    }
    // Convex, either orientation: the point is on one side of every edge.
    let sign = 0;
    const n = t.verts.length;
    for (let i = 0; i < n; i++) {
      const a = t.verts[i], b = t.verts[(i + 1) % n];
      const cr = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
      if (cr !== 0) {
        if (sign === 0) sign = Math.sign(cr);
        else if (Math.sign(cr) !== sign) return false;
      }
    }
    return true;
  }

  // ---- the view ----

  const mapEl = document.getElementById("map");
  const layers = {
    threats: document.getElementById("layer-threats"),
    paths: document.getElementById("layer-paths"),
    markers: document.getElementById("layer-markers"),
  };
  const tooltip = document.getElementById("tooltip");
  const slider = document.getElementById("time");
  const timeText = document.getElementById("time-text");
  const playButton = document.getElementById("play");
  const rateSelect = document.getElementById("rate");

  const area = scenario.area;
  const view = { pxPerM: 1, ox: 0, oy: 0, width: 0, height: 0, dpr: 1 };
  const state = {
    time: 0, playing: false, lastTick: 0, rate: 1,
    hover: null, selected: null,
    counts: { paths: 0, pieces: 0, threats: 0 },
    markers: new Map(),
  };
  const stats = { staticRenders: [], frames: [], rafIntervals: [], hitTests: [] };
  function keep(list, v) { list.push(v); if (list.length > 600) list.shift(); }

  // Room around the area for the grid labels: left and bottom, pixels.
  const MARGIN = { left: 40, right: 14, top: 14, bottom: 24 };

  function fitView() {
    const w = area.max_m[0] - area.min_m[0];
    const h = area.max_m[1] - area.min_m[1];
    const aw = view.width - MARGIN.left - MARGIN.right, ah = view.height - MARGIN.top - MARGIN.bottom;
    view.pxPerM = Math.min(aw / w, ah / h);
    view.ox = MARGIN.left + (aw - view.pxPerM * w) / 2 - view.pxPerM * area.min_m[0];
    view.oy = MARGIN.top + (ah + view.pxPerM * h) / 2 + view.pxPerM * area.min_m[1];
  }
  function sx(x) { return view.ox + view.pxPerM * x; }
  function sy(y) { return view.oy - view.pxPerM * y; }
  function wx(px) { return (px - view.ox) / view.pxPerM; }
  function wy(py) { return (view.oy - py) / view.pxPerM; }

  function sizeCanvases() {
    const r = mapEl.getBoundingClientRect();
    view.width = r.width; view.height = r.height;
    view.dpr = window.devicePixelRatio || 1;
    for (const c of Object.values(layers)) {
      c.width = Math.max(1, Math.round(r.width * view.dpr));
      c.height = Math.max(1, Math.round(r.height * view.dpr));
    }
  }
  function context(c) {
    const ctx = c.getContext("2d");
    ctx.setTransform(view.dpr, 0, 0, view.dpr, 0, 0);
    ctx.clearRect(0, 0, view.width, view.height);
    return ctx;
  }

  function visible(box) {
    return sx(box[2]) >= 0 && sx(box[0]) <= view.width && sy(box[1]) >= 0 && sy(box[3]) <= view.height;
  }

  function niceStep(span) {
    const raw = span / 8;
    const p = Math.pow(10, Math.floor(Math.log10(raw)));
    for (const m of [1, 2, 5, 10]) if (m * p >= raw) return m * p;
    return 10 * p;
  }

  function drawGrid(ctx) {
    const x0 = area.min_m[0], y0 = area.min_m[1], x1 = area.max_m[0], y1 = area.max_m[1];
    ctx.fillStyle = "#fbfbf7";
    ctx.fillRect(sx(x0), sy(y1), sx(x1) - sx(x0), sy(y0) - sy(y1));
    const step = niceStep(Math.max(wx(view.width) - wx(0), 1));
    ctx.strokeStyle = "#e4e4dc";
    ctx.lineWidth = 1;
    ctx.fillStyle = "#777";
    ctx.font = "10px sans-serif";
    ctx.beginPath();
    ctx.textAlign = "center";
    for (let x = Math.ceil(x0 / step) * step; x <= x1; x += step) {
      ctx.moveTo(sx(x), sy(y0)); ctx.lineTo(sx(x), sy(y1));
      ctx.fillText(String(+(x / 1000).toFixed(3)), sx(x), sy(y0) + 13);
    }
    ctx.textAlign = "right";
    for (let y = Math.ceil(y0 / step) * step; y <= y1; y += step) {
      ctx.moveTo(sx(x0), sy(y)); ctx.lineTo(sx(x1), sy(y));
      ctx.fillText(String(+(y / 1000).toFixed(3)), sx(x0) - 4, sy(y) + 3);
    }
    ctx.stroke();
    ctx.fillText("km", sx(x0) - 14, sy(y0) + 13);
    ctx.textAlign = "left";
    ctx.strokeStyle = "#444";
    ctx.strokeRect(sx(x0), sy(y1), sx(x1) - sx(x0), sy(y0) - sy(y1));
  }

  function threatSubpath(ctx, t) {
    if (t.kind === "circle") {
      ctx.moveTo(sx(t.cx) + t.r * view.pxPerM, sy(t.cy));
      ctx.arc(sx(t.cx), sy(t.cy), t.r * view.pxPerM, 0, TAU);
    } else if (t.kind === "ellipse") {
      // Screen y points down: a counter-clockwise azimuth is a negative canvas rotation.
      const rot = -t.az;
      ctx.moveTo(sx(t.cx) + Math.cos(rot) * t.a * view.pxPerM, sy(t.cy) + Math.sin(rot) * t.a * view.pxPerM);
      ctx.ellipse(sx(t.cx), sy(t.cy), t.a * view.pxPerM, t.b * view.pxPerM, rot, 0, TAU);
    } else {
      ctx.moveTo(sx(t.verts[0][0]), sy(t.verts[0][1]));
      for (let i = 1; i < t.verts.length; i++) ctx.lineTo(sx(t.verts[i][0]), sy(t.verts[i][1]));
      ctx.closePath();
    }
  }

  function renderThreats() {
    const t0 = performance.now();
    const ctx = context(layers.threats);
    drawGrid(ctx);
    // One path for every visible threat: one fill and one stroke call in all.
    ctx.beginPath();
    let n = 0;
    for (const t of threats) {
      if (!visible(t.box)) continue;
      threatSubpath(ctx, t);
      n++;
    }
    ctx.fillStyle = THREAT_FILL;
    ctx.fill("nonzero");
    ctx.strokeStyle = THREAT_STROKE;
    ctx.lineWidth = 1;
    ctx.stroke();
    state.counts.threats = n;
    keep(stats.staticRenders, { layer: "threats", ms: performance.now() - t0 });
  }

  // A path piece as canvas calls, arcs split into at most half turns so a loop of one turn
  // or more ends where it should.
  function pieceSubpath(ctx, p) {
    if (p.kind === "segment") {
      ctx.lineTo(sx(p.end.x_m), sy(p.end.y_m));
      return;
    }
    const parts = Math.max(1, Math.ceil(Math.abs(p.sweep_rad) / Math.PI));
    const cx = sx(p.center.x_m), cy = sy(p.center.y_m), r = p.radius_m * view.pxPerM;
    for (let k = 0; k < parts; k++) {
      const a0 = p.start_angle_rad + (p.sweep_rad * k) / parts;
      const a1 = p.start_angle_rad + (p.sweep_rad * (k + 1)) / parts;
      ctx.arc(cx, cy, r, -a0, -a1, p.sweep_rad > 0);
    }
  }

  function strokePath(ctx, f, width) {
    const path = f.uav.path;
    if (path.length === 0) return 0;
    const first = poseOnPiece(path[0], 0);
    ctx.beginPath();
    ctx.moveTo(sx(first.x_m), sy(first.y_m));
    for (const p of path) pieceSubpath(ctx, p);
    ctx.strokeStyle = f.colour;
    ctx.lineWidth = width;
    ctx.lineJoin = "round";
    ctx.stroke();
    return path.length;
  }

  function arrow(ctx, x, y, heading, lengthPx, colour) {
    const ex = x + Math.cos(heading) * lengthPx, ey = y - Math.sin(heading) * lengthPx;
    ctx.beginPath();
    ctx.moveTo(x, y); ctx.lineTo(ex, ey);
    const back = heading + Math.PI;
    for (const side of [-0.45, 0.45]) {
      ctx.moveTo(ex, ey);
      ctx.lineTo(ex + Math.cos(back + side) * 7, ey - Math.sin(back + side) * 7);
    }
    ctx.strokeStyle = colour;
    ctx.lineWidth = 1.6;
    ctx.stroke();
  }

  function drawTargets(ctx) {
    ctx.font = "11px sans-serif";
    for (const t of scenario.targets) {
      const x = sx(t.position_m[0]), y = sy(t.position_m[1]);
      ctx.beginPath();
      ctx.setLineDash([4, 3]);
      ctx.arc(x, y, t.attack_radius_m * view.pxPerM, 0, TAU);
      ctx.strokeStyle = "#555"; ctx.lineWidth = 0.8; ctx.stroke();
      ctx.setLineDash([]);
      ctx.beginPath();
      ctx.moveTo(x - 6, y - 6); ctx.lineTo(x + 6, y + 6);
      ctx.moveTo(x - 6, y + 6); ctx.lineTo(x + 6, y - 6);
      ctx.strokeStyle = "#111"; ctx.lineWidth = 2.2; ctx.stroke();
      ctx.fillStyle = "#111";
      ctx.fillText(t.target_id, x + 8, y + 14);
    }
  }

  function renderPaths() {
    const t0 = performance.now();
    const ctx = context(layers.paths);
    let paths = 0, pieces = 0;
    const labels = flights.length <= 16;
    for (const f of flights) {
      const width = state.selected && state.selected.kind === "uav" && state.selected.id === f.uav.uav_id ? 4 : 2;
      const n = strokePath(ctx, f, width);
      if (n > 0) { paths++; pieces += n; }
    }
    drawTargets(ctx);
    ctx.font = "11px sans-serif";
    for (const f of flights) {
      const u = f.uav;
      const x = sx(u.start.x_m), y = sy(u.start.y_m);
      arrow(ctx, x, y, u.start.heading_rad, 20, f.colour);
      ctx.fillStyle = f.colour; ctx.fillRect(x - 4, y - 4, 8, 8);
      ctx.strokeStyle = "#000"; ctx.lineWidth = 0.8; ctx.strokeRect(x - 4, y - 4, 8, 8);
      const rx = sx(u.rendezvous.x_m), ry = sy(u.rendezvous.y_m);
      arrow(ctx, rx, ry, u.rendezvous.heading_rad, 24, "#000");
      ctx.beginPath(); ctx.arc(rx, ry, 3.5, 0, TAU);
      ctx.fillStyle = "#fff"; ctx.fill();
      ctx.strokeStyle = f.colour; ctx.lineWidth = 1.5; ctx.stroke();
      if (labels) { ctx.fillStyle = f.colour; ctx.fillText(u.uav_id, x + 7, y + 15); }
      const m = u.maneuver;
      if (labels && m.kind === "circling") {
        ctx.fillText(u.uav_id + " circling x" + m.loops, sx(m.at.x_m) + 8, sy(m.at.y_m) - 8);
      } else if (labels && m.kind === "detour") {
        ctx.fillText(u.uav_id + " detour", sx(m.pose_b.x_m) + 8, sy(m.pose_b.y_m) - 8);
      }
    }
    state.counts.paths = paths;
    state.counts.pieces = pieces;
    keep(stats.staticRenders, { layer: "paths", ms: performance.now() - t0 });
  }

  function drawHighlight(ctx) {
    for (const item of [state.selected, state.hover]) {
      if (!item || item.kind !== "threat") continue;
      ctx.beginPath();
      threatSubpath(ctx, threats[item.id]);
      ctx.strokeStyle = "#7a0000"; ctx.lineWidth = 2.5; ctx.stroke();
    }
  }

  function renderMarkers() {
    const t0 = performance.now();
    const ctx = context(layers.markers);
    drawHighlight(ctx);
    ctx.font = "bold 11px sans-serif";
    const labels = flights.length <= 16;
    for (const f of flights) {
      const p = poseAt(f, state.time);
      const x = sx(p.x_m), y = sy(p.y_m);
      // Map pixels: the page may scroll between this frame and a hover.
      state.markers.set(f.uav.uav_id, { x: x, y: y });
      const picked = (state.selected && state.selected.id === f.uav.uav_id) ||
        (state.hover && state.hover.id === f.uav.uav_id);
      const size = (picked ? 12 : 9) * (labels ? 1 : 0.75);
      const c = Math.cos(p.heading_rad), s = -Math.sin(p.heading_rad);
      ctx.beginPath();
      ctx.moveTo(x + c * size * 1.4, y + s * size * 1.4);
      ctx.lineTo(x - c * size + s * size * 0.9, y - s * size - c * size * 0.9);
      ctx.lineTo(x - c * size * 0.4, y - s * size * 0.4);
      ctx.lineTo(x - c * size - s * size * 0.9, y - s * size + c * size * 0.9);
      ctx.closePath();
      ctx.lineJoin = "round";
      ctx.strokeStyle = "#fff"; ctx.lineWidth = 4; ctx.stroke();
      ctx.fillStyle = f.colour; ctx.fill();
      ctx.strokeStyle = "#000"; ctx.lineWidth = picked ? 2 : 1; ctx.stroke();
      if (labels || picked) {
        ctx.fillStyle = "#000";
        ctx.fillText(f.uav.uav_id, x + 10, y - 9);
      }
    }
    keep(stats.frames, performance.now() - t0);
  }

  let staticPending = false;
  function renderStatic() {
    renderThreats();
    renderPaths();
    renderMarkers();
  }
  function requestStatic() {
    if (staticPending) return;
    staticPending = true;
    requestAnimationFrame(function () { staticPending = false; renderStatic(); });
  }

  // ---- time ----

  function fmt(v, d) { return v === null || v === undefined || !isFinite(v) ? "-" : v.toFixed(d); }

  function setTime(t) {
    state.time = Math.min(Math.max(t, 0), endTime);
    slider.value = String(state.time);
    timeText.textContent = "t = " + fmt(state.time, 1) + " s / " + fmt(endTime, 1) + " s";
    renderMarkers();
    if (state.selected && state.selected.kind === "uav") showDetails(state.selected);
  }

  function tick(now) {
    if (!state.playing) return;
    if (state.lastTick) keep(stats.rafIntervals, now - state.lastTick);
    const dt = state.lastTick ? (now - state.lastTick) / 1000 : 0;
    state.lastTick = now;
    let t = state.time + dt * state.rate;
    if (t >= endTime) { t = endTime; setPlaying(false); }
    setTime(t);
    if (state.playing) requestAnimationFrame(tick);
  }

  function setPlaying(on) {
    state.playing = on;
    state.lastTick = 0;
    playButton.textContent = on ? "\u275A\u275A Pause" : "\u25B6 Play";
    playButton.setAttribute("aria-label", on ? "pause" : "play");
    if (on) {
      if (state.time >= endTime) setTime(0);
      requestAnimationFrame(tick);
    }
  }

  // ---- hover, click, details ----

  function hitTest(clientX, clientY) {
    const t0 = performance.now();
    const rect = mapEl.getBoundingClientRect();
    let best = null, bestD = 12 * 12;
    const px = clientX - rect.left, py = clientY - rect.top;
    for (const [id, m] of state.markers) {
      const d = (m.x - px) ** 2 + (m.y - py) ** 2;
      if (d <= bestD) { bestD = d; best = { kind: "uav", id: id }; }
    }
    if (!best) {
      const x = wx(px), y = wy(py);
      for (let i = threats.length - 1; i >= 0; i--) {
        if (threatContains(threats[i], x, y)) { best = { kind: "threat", id: i }; break; }
      }
    }
    keep(stats.hitTests, performance.now() - t0);
    return best;
  }

  function maneuverText(m) {
    if (m.kind === "speed_control") return "speed control";
    if (m.kind === "circling") return "circling x" + m.loops + " (" + m.direction + ", r " + fmt(m.radius_m, 0) + " m)";
    return "detour (+" + fmt(m.extra_length_m / 1000, 3) + " km)";
  }

  function uavLines(f) {
    const u = f.uav;
    const p = poseAt(f, state.time);
    const deg = ((p.heading_rad * 180 / Math.PI) % 360 + 360) % 360;
    return [
      ["UAV", u.uav_id], ["target", u.target_id], ["time", fmt(state.time, 1) + " s"],
      ["position", fmt(p.x_m, 0) + ", " + fmt(p.y_m, 0) + " m"],
      ["heading", fmt(deg, 1) + "\u00b0 (ccw from east)"],
      ["speed", fmt(speedAt(f, state.time), 2) + " m/s"],
      ["flown", fmt(distanceAt(f, state.time) / 1000, 3) + " / " + fmt(f.total_m / 1000, 3) + " km"],
      ["arrival", fmt(u.arrival_s, 2) + " s (target " + fmt(u.target_arrival_s, 2) + ")"],
      ["maneuver", maneuverText(u.maneuver)],
      ["planner", u.statistics.planner],
      ["clearance", u.min_clearance ? fmt(u.min_clearance.distance_m, 1) + " m at " + fmt(u.min_clearance.time_s, 1) + " s" : "-"],
      ["checks", u.check.passed ? "passed" : "FAILED"],
    ];
  }

  function threatLines(t) {
    const lines = [["threat", "#" + (t.index + 1) + " (" + t.kind + ")"], ["centre", fmt(t.cx, 0) + ", " + fmt(t.cy, 0) + " m"]];
    const s = t.spec;
    if (s.Circle) lines.push(["radius", fmt(s.Circle.radius_m, 1) + " m"]);
    if (s.Ellipse) {
      lines.push(["semi-axes", fmt(t.a, 1) + " x " + fmt(t.b, 1) + " m"]);
      lines.push(["azimuth", fmt(t.az * 180 / Math.PI, 1) + "\u00b0"]);
    }
    if (s.Triangle) {
      lines.push(["side", fmt(s.Triangle.side_m, 1) + " m"]);
      lines.push(["azimuth", fmt(s.Triangle.azimuth_rad * 180 / Math.PI, 1) + "\u00b0"]);
    }
    if (s.Polygon) lines.push(["vertices", String(t.verts.length)]);
    return lines;
  }

  function linesOf(item) {
    if (!item) return null;
    return item.kind === "uav" ? uavLines(flightById.get(item.id)) : threatLines(threats[item.id]);
  }

  function showDetails(item) {
    const box = document.getElementById("details");
    const lines = linesOf(item);
    box.textContent = "";
    if (!lines) {
      const p = document.createElement("p");
      p.className = "hint";
      p.textContent = "Hover or click a UAV, a threat or a table row.";
      box.appendChild(p);
      return;
    }
    const dl = document.createElement("dl");
    for (const [k, v] of lines) {
      const dt = document.createElement("dt"); dt.textContent = k;
      const dd = document.createElement("dd"); dd.textContent = v;
      dl.append(dt, dd);
    }
    box.appendChild(dl);
  }

  function showTooltip(item, clientX, clientY) {
    const lines = linesOf(item);
    if (!lines) { tooltip.hidden = true; return; }
    tooltip.textContent = lines.slice(0, 7).map(function (l) { return l[0] + ": " + l[1]; }).join("\n");
    const rect = mapEl.getBoundingClientRect();
    tooltip.hidden = false;
    let x = clientX - rect.left + 14, y = clientY - rect.top + 14;
    if (x + tooltip.offsetWidth > rect.width) x = clientX - rect.left - tooltip.offsetWidth - 10;
    if (y + tooltip.offsetHeight > rect.height) y = clientY - rect.top - tooltip.offsetHeight - 10;
    tooltip.style.left = x + "px";
    tooltip.style.top = y + "px";
  }

  function same(a, b) { return (!a && !b) || (a && b && a.kind === b.kind && a.id === b.id); }

  function select(item) {
    const pathsChange = (state.selected && state.selected.kind === "uav") || (item && item.kind === "uav");
    state.selected = item;
    for (const row of document.querySelectorAll("#uav-table tbody tr")) {
      row.classList.toggle("selected", !!item && item.kind === "uav" && row.dataset.uav === item.id);
    }
    showDetails(item);
    if (pathsChange) renderPaths();
    renderMarkers();
  }

  // ---- page: title, legend, table, controls, events ----

  function buildPage() {
    document.getElementById("title").textContent = scenario.name + ": " + report.uavs.length + " UAVs, " + threats.length + " threats";
    const sub = document.getElementById("subtitle");
    const o = report.outcome;
    sub.append(report.settings.planner_name + ", seed " + report.settings.planner.seed +
      "; common arrival " + fmt(o.reference_time_s, 2) + " s, largest ETA error " + fmt(o.max_eta_error_s, 3) + " s; ");
    const v = document.createElement("span");
    v.className = o.verified ? "ok" : "bad";
    v.textContent = o.verified ? "verified" : "NOT verified";
    sub.append(v, " (sead " + report.generator.version + ", report format " + report.format_version + ")");

    const legend = document.getElementById("legend");
    const items = [["threat (true shape)", THREAT_FILL, THREAT_STROKE], ["target, attack radius", "#fff", "#111"],
      ["rendezvous point, attack heading", "#fff", "#000"], ["start pose", "#999", "#000"]];
    for (const [text, fill, stroke] of items) {
      const li = document.createElement("li");
      const sw = document.createElement("span");
      sw.className = "swatch"; sw.style.background = fill; sw.style.borderColor = stroke;
      li.append(sw, text);
      legend.appendChild(li);
    }
    for (const f of flights.slice(0, 12)) {
      const li = document.createElement("li");
      const sw = document.createElement("span");
      sw.className = "swatch"; sw.style.background = f.colour;
      li.append(sw, f.uav.uav_id + " path and marker");
      legend.appendChild(li);
    }
    if (flights.length > 12) {
      const li = document.createElement("li");
      li.textContent = "... and " + (flights.length - 12) + " more UAVs (see the table)";
      legend.appendChild(li);
    }

    const body = document.querySelector("#uav-table tbody");
    for (const f of flights) {
      const u = f.uav;
      const tr = document.createElement("tr");
      tr.dataset.uav = u.uav_id;
      const speed = u.speed_profile.length ? u.speed_profile[0].speed_mps : 0;
      const cells = [u.uav_id, u.target_id, u.statistics.planner, maneuverText(u.maneuver),
        fmt(u.dpl_before_m / 1000, 3), fmt(u.dpl_after_m / 1000, 3), fmt(speed, 2), fmt(u.arrival_s, 2),
        fmt(u.eta_error_s, 4), u.min_clearance ? fmt(u.min_clearance.distance_m, 1) : "-", u.check.passed ? "passed" : "FAILED"];
      cells.forEach(function (text, i) {
        const td = document.createElement("td");
        if (i === 0) {
          const sw = document.createElement("span");
          sw.className = "swatch"; sw.style.background = f.colour; sw.style.marginRight = "5px";
          td.appendChild(sw);
        }
        td.append(text);
        if (i === 10 && !u.check.passed) td.className = "bad";
        tr.appendChild(td);
      });
      tr.addEventListener("click", function () {
        const item = { kind: "uav", id: u.uav_id };
        select(same(state.selected, item) ? null : item);
      });
      body.appendChild(tr);
    }

    slider.max = String(endTime);
    const rates = [1, 2, 5, 10, 20, 50, 100, 200];
    const wanted = endTime / 20;
    let chosen = rates[0];
    for (const r of rates) if (r <= wanted) chosen = r;
    for (const r of rates) {
      const opt = document.createElement("option");
      opt.value = String(r); opt.textContent = r + "x";
      if (r === chosen) opt.selected = true;
      rateSelect.appendChild(opt);
    }
    state.rate = chosen;
  }

  function bindEvents() {
    slider.addEventListener("input", function () { setTime(parseFloat(slider.value)); });
    playButton.addEventListener("click", function () { setPlaying(!state.playing); });
    rateSelect.addEventListener("change", function () { state.rate = parseFloat(rateSelect.value); });
    let drag = null;
    mapEl.addEventListener("mousedown", function (e) {
      drag = { x: e.clientX, y: e.clientY, ox: view.ox, oy: view.oy, moved: false };
    });
    window.addEventListener("mouseup", function (e) {
      if (drag && !drag.moved) {
        const hit = hitTest(e.clientX, e.clientY);
        select(same(state.selected, hit) ? null : hit);
      }
      drag = null;
      mapEl.classList.remove("dragging");
    });
    mapEl.addEventListener("mousemove", function (e) {
      if (drag && (Math.abs(e.clientX - drag.x) + Math.abs(e.clientY - drag.y) > 3 || drag.moved)) {
        drag.moved = true;
        mapEl.classList.add("dragging");
        view.ox = drag.ox + e.clientX - drag.x;
        view.oy = drag.oy + e.clientY - drag.y;
        tooltip.hidden = true;
        requestStatic();
        return;
      }
      const hit = hitTest(e.clientX, e.clientY);
      if (!same(hit, state.hover)) { state.hover = hit; renderMarkers(); }
      showTooltip(hit, e.clientX, e.clientY);
    });
    mapEl.addEventListener("mouseleave", function () {
      tooltip.hidden = true;
      if (state.hover) { state.hover = null; renderMarkers(); }
    });
    mapEl.addEventListener("wheel", function (e) {
      e.preventDefault();
      const rect = mapEl.getBoundingClientRect();
      const px = e.clientX - rect.left, py = e.clientY - rect.top;
      const k = Math.exp(-e.deltaY * 0.0015);
      const x = wx(px), y = wy(py);
      view.pxPerM *= k;
      view.ox = px - view.pxPerM * x;
      view.oy = py + view.pxPerM * y;
      requestStatic();
    }, { passive: false });
    mapEl.addEventListener("dblclick", function () { fitView(); requestStatic(); });
    mapEl.addEventListener("keydown", function (e) {
      if (e.key === " ") { e.preventDefault(); setPlaying(!state.playing); }
    });
    let resizePending = false;
    window.addEventListener("resize", function () {
      if (resizePending) return;
      resizePending = true;
      requestAnimationFrame(function () {
        resizePending = false;
        const oldW = view.width, oldH = view.height;
        sizeCanvases();
        if (oldW !== view.width || oldH !== view.height) { fitView(); renderStatic(); }
      });
    });
  }

  buildPage();
  bindEvents();
  sizeCanvases();
  fitView();
  renderStatic();
  setTime(0);

  window.seadViewer = {
    pathCount: function () { return state.counts.paths; },
    pieceCount: function () { return state.counts.pieces; },
    threatCount: function () { return state.counts.threats; },
    uavIds: function () { return flights.map(function (f) { return f.uav.uav_id; }); },
    endTime: function () { return endTime; },
    time: function () { return state.time; },
    setTime: setTime,
    positionAt: function (id, t) { const f = flightById.get(id); return f ? poseAt(f, t) : null; },
    markerScreenPosition: function (id) {
      const m = state.markers.get(id);
      if (!m) return null;
      const rect = mapEl.getBoundingClientRect();
      return { x: rect.left + m.x, y: rect.top + m.y };
    },
    transform: function () {
      const rect = mapEl.getBoundingClientRect();
      return { px_per_m: view.pxPerM, offset_x: rect.left + view.ox, offset_y: rect.top + view.oy };
    },
    stats: function () {
      return { static_renders: stats.staticRenders.slice(), frames_ms: stats.frames.slice(),
        raf_intervals_ms: stats.rafIntervals.slice(), hit_tests_ms: stats.hitTests.slice(), playing: state.playing };
    },
    hitTest: hitTest,
  };
})();
