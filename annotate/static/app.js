// gtd-annotate page: polygon labelling of grasp types on a canvas, saved as labelme JSON.
// Plain browser JavaScript, no build step. Image coordinates follow gtd.masks: (x, y) with pixel
// centres at integers, so a polygon's outline on screen is exactly what the mask rasteriser fills.
"use strict";

(() => {
  const $ = (id) => document.getElementById(id);
  const canvas = $("canvas");
  const ctx = canvas.getContext("2d");

  const VERTEX_HIT_PX = 7; // screen pixels within which a vertex is hit
  const EDGE_HIT_PX = 5; // screen pixels within which an edge is hit
  const SAME_POINT_PX = 2; // a click this close to the last point adds nothing
  const AUTOSAVE_MS = 300; // delay after the last change before saving
  const HISTORY_LIMIT = 300;
  const HISTORY_CHARS = 40e6; // undo snapshots kept in all (1,000 polygons are ~0.3 MB each)
  const TAG_LIMIT = 150; // above this many visible polygons only the selected one has a name tag
  const DRAG_PX = 4; // a press that moves less than this is a click
  const REVIEW_STATES = ["todo", "labelled", "needs_review", "accepted"];
  const VIEW_MODES = ["rgb", "depth", "blend"];
  const POLY_MIN_POINTS = { polygon: 3, linestrip: 2, points: 1 };

  const state = {
    config: null,
    types: [],
    images: [],
    visibleIds: [],
    currentId: null,
    image: null,
    width: 0,
    height: 0,
    docBase: null, // the loaded labelme document without its shapes (unknown keys round-trip)
    shapes: [], // labelme shape objects; only label and points are changed here
    readOnly: false,
    selected: -1,
    selectedVertex: -1,
    drawing: null, // points of the polygon being drawn, or null
    typeIndex: 0,
    mode: "draw",
    hidden: new Set(),
    undo: [],
    redo: [],
    view: { scale: 1, ox: 0, oy: 0 }, // screen = image * scale + offset (CSS pixels)
    mouse: null, // last pointer position, image coordinates
    drag: null,
    spaceDown: false,
    proposals: [],
    saveTimer: null,
    saving: null,
    savePending: false,
    dirty: false,
    changes: 0,
    saveCount: 0,
    lastError: null,
    openSeq: 0,
    shapesVersion: 0, // bumped on every change of the shapes: the cached layer's key
    options: { layerCache: true },
    renderStats: { frames: 0, full: 0, lastMs: 0, maxMs: 0, totalMs: 0 },
    tagsTaken: [],
    status: "todo", // review status of the open image (gtd.review)
    hasDepth: false,
    viewMode: "rgb",
    depthImage: null,
    assist: null, // {box, positive, negative, shape, type, seq} while an assisted polygon is refined
    assistSeq: 0,
    brushRadius: 6, // image pixels
    brushPending: 0, // brush strokes sent to the server and not yet answered
    shiftDown: false,
    replace: false, // the next save may replace a label file that does not open
  };

  // ---------------------------------------------------------------- server
  async function api(path, options = {}) {
    const response = await fetch(path, options);
    let body = null;
    try {
      body = await response.json();
    } catch (_) {
      body = null;
    }
    if (!response.ok) {
      const message = body && body.error ? body.error : `HTTP ${response.status}`;
      const err = new Error(message);
      err.status = response.status;
      throw err;
    }
    return body;
  }

  const idUrl = (prefix, id) => `${prefix}${encodeURIComponent(id)}`;

  function setStatus(text, kind = "") {
    const el = $("status");
    el.textContent = text;
    el.className = kind;
  }

  // ---------------------------------------------------------------- geometry
  function toScreen(p) {
    const v = state.view;
    return [p[0] * v.scale + v.ox, p[1] * v.scale + v.oy];
  }

  function clientToImage(clientX, clientY) {
    const rect = canvas.getBoundingClientRect();
    const v = state.view;
    return [(clientX - rect.left - v.ox) / v.scale, (clientY - rect.top - v.oy) / v.scale];
  }

  function clampPoint(p) {
    // Inside the image, rounded to 1/100 pixel so the JSON stays readable.
    const x = Math.min(Math.max(p[0], 0), state.width - 1);
    const y = Math.min(Math.max(p[1], 0), state.height - 1);
    return [Math.round(x * 100) / 100, Math.round(y * 100) / 100];
  }

  const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

  function segmentProjection(p, a, b) {
    const dx = b[0] - a[0];
    const dy = b[1] - a[1];
    const len2 = dx * dx + dy * dy;
    const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
    const q = [a[0] + t * dx, a[1] + t * dy];
    return { point: q, distance: dist(p, q) };
  }

  function pointInPolygon(p, pts) {
    let inside = false;
    for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
      const [xi, yi] = pts[i];
      const [xj, yj] = pts[j];
      if (yi > p[1] !== yj > p[1] && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) inside = !inside;
    }
    return inside;
  }

  function shapeContains(s, p, tolerance) {
    const pts = s.points;
    switch (s.shape_type || "polygon") {
      case "polygon":
        return pointInPolygon(p, pts);
      case "rectangle":
      case "mask": {
        const [a, b] = pts;
        return (
          p[0] >= Math.min(a[0], b[0]) && p[0] <= Math.max(a[0], b[0]) &&
          p[1] >= Math.min(a[1], b[1]) && p[1] <= Math.max(a[1], b[1])
        );
      }
      case "circle":
        return dist(p, pts[0]) <= dist(pts[1], pts[0]);
      case "line":
      case "linestrip":
        for (let i = 0; i + 1 < pts.length; i++) {
          if (segmentProjection(p, pts[i], pts[i + 1]).distance <= Math.max(tolerance, 5)) return true;
        }
        return false;
      default: // point, points
        return pts.some((q) => dist(p, q) <= Math.max(tolerance, 5));
    }
  }

  function visibleShape(i) {
    return !state.hidden.has(state.shapes[i].label);
  }

  function hitVertex(p) {
    // Selected shape first, then the others from the top down.
    const tol = VERTEX_HIT_PX / state.view.scale;
    const order = [];
    if (state.selected >= 0) order.push(state.selected);
    for (let i = state.shapes.length - 1; i >= 0; i--) if (i !== state.selected) order.push(i);
    for (const i of order) {
      if (!visibleShape(i)) continue;
      const pts = state.shapes[i].points;
      for (let k = 0; k < pts.length; k++) if (dist(p, pts[k]) <= tol) return { shape: i, vertex: k };
    }
    return null;
  }

  function hitEdge(p) {
    const i = state.selected;
    if (i < 0 || !visibleShape(i)) return null;
    const s = state.shapes[i];
    const type = s.shape_type || "polygon";
    if (type !== "polygon" && type !== "linestrip") return null;
    const pts = s.points;
    const n = type === "polygon" ? pts.length : pts.length - 1;
    let best = null;
    for (let k = 0; k < n; k++) {
      const proj = segmentProjection(p, pts[k], pts[(k + 1) % pts.length]);
      if (proj.distance * state.view.scale <= EDGE_HIT_PX && (!best || proj.distance < best.distance)) {
        best = { shape: i, index: k + 1, point: proj.point, distance: proj.distance };
      }
    }
    return best;
  }

  function hitShapes(p) {
    const tol = EDGE_HIT_PX / state.view.scale;
    const hits = [];
    for (let i = state.shapes.length - 1; i >= 0; i--) {
      if (visibleShape(i) && shapeContains(state.shapes[i], p, tol)) hits.push(i);
    }
    return hits;
  }

  // ---------------------------------------------------------------- view
  function resizeCanvas() {
    const dpr = window.devicePixelRatio || 1;
    const w = canvas.clientWidth;
    const h = canvas.clientHeight;
    canvas.width = Math.max(1, Math.round(w * dpr));
    canvas.height = Math.max(1, Math.round(h * dpr));
    requestRender();
  }

  function fitView() {
    if (!state.image) return;
    const cw = canvas.clientWidth;
    const ch = canvas.clientHeight;
    const margin = 20;
    const scale = Math.max(0.01, Math.min((cw - 2 * margin) / state.width, (ch - 2 * margin) / state.height));
    // The image spans [-0.5, W - 0.5] in image coordinates (pixel centres at integers).
    state.view = {
      scale,
      ox: (cw - state.width * scale) / 2 + 0.5 * scale,
      oy: (ch - state.height * scale) / 2 + 0.5 * scale,
    };
    requestRender();
  }

  function zoomAt(screen, factor) {
    const v = state.view;
    const scale = Math.min(64, Math.max(0.05, v.scale * factor));
    const f = scale / v.scale;
    state.view = { scale, ox: screen[0] - (screen[0] - v.ox) * f, oy: screen[1] - (screen[1] - v.oy) * f };
    requestRender();
  }

  function canvasCentre() {
    return [canvas.clientWidth / 2, canvas.clientHeight / 2];
  }

  // ---------------------------------------------------------------- drawing
  const layer = { canvas: document.createElement("canvas"), ctx: null, key: null };
  layer.ctx = layer.canvas.getContext("2d");
  let g = ctx; // the context the drawing functions paint on: the screen, or the cached layer
  let renderQueued = false;
  function requestRender() {
    if (renderQueued) return;
    renderQueued = true;
    requestAnimationFrame(() => {
      renderQueued = false;
      render();
    });
  }

  function typeColour(label, alpha) {
    const t = state.types.find((x) => x.name === label);
    const [r, g, b] = t ? t.colour : [200, 200, 200];
    return `rgba(${r}, ${g}, ${b}, ${alpha})`;
  }

  function tracePath(s) {
    const pts = s.points.map(toScreen);
    const type = s.shape_type || "polygon";
    g.beginPath();
    if (type === "rectangle" || type === "mask") {
      const [a, b] = pts;
      g.rect(Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1]));
      return true;
    }
    if (type === "circle") {
      g.arc(pts[0][0], pts[0][1], dist(pts[0], pts[1]), 0, 2 * Math.PI);
      return true;
    }
    if (type === "point" || type === "points") {
      for (const p of pts) {
        g.moveTo(p[0] + 5, p[1]);
        g.arc(p[0], p[1], 5, 0, 2 * Math.PI);
      }
      return true;
    }
    pts.forEach((p, k) => (k === 0 ? g.moveTo(p[0], p[1]) : g.lineTo(p[0], p[1])));
    if (type === "polygon") {
      g.closePath();
      return true;
    }
    return false; // line, linestrip: stroke only
  }

  function drawShape(s, { selected = false, proposal = false } = {}) {
    const filled = tracePath(s);
    if (filled) {
      g.fillStyle = typeColour(s.label, selected ? 0.5 : proposal ? 0.18 : 0.32);
      g.fill();
    }
    g.setLineDash(proposal ? [6, 4] : []);
    g.lineWidth = selected ? 3 : 2;
    g.strokeStyle = typeColour(s.label, 1);
    g.stroke();
    if (selected) {
      g.lineWidth = 1;
      g.strokeStyle = "rgba(255, 255, 255, 0.9)";
      g.stroke();
    }
    g.setLineDash([]);
  }

  function drawVertices(s, selectedVertex) {
    s.points.forEach((p, k) => {
      const [x, y] = toScreen(p);
      g.fillStyle = k === selectedVertex ? "#ffffff" : typeColour(s.label, 1);
      g.strokeStyle = "#000";
      g.lineWidth = 1;
      g.fillRect(x - 4, y - 4, 8, 8);
      g.strokeRect(x - 4, y - 4, 8, 8);
    });
  }

  function drawTag(s, taken) {
    // A name tag above the polygon's top vertex, moved down while it would cover another tag.
    let top = s.points[0];
    for (const p of s.points) if (p[1] < top[1]) top = p;
    const [x, y0] = toScreen(top);
    g.font = "12px system-ui, sans-serif";
    const w = g.measureText(s.label).width + 8;
    const overlaps = (y) => taken.some((r) => Math.abs(r.x - x) < (r.w + w) / 2 && Math.abs(r.y - y) < 16);
    let y = y0 - 20;
    for (let k = 0; k < 6 && overlaps(y); k++) y += 17;
    taken.push({ x, y, w });
    g.fillStyle = typeColour(s.label, 0.85);
    g.fillRect(x - w / 2, y, w, 16);
    g.fillStyle = "#fff";
    g.textAlign = "center";
    g.textBaseline = "middle";
    g.fillText(s.label, x, y + 8);
  }

  function render() {
    const t0 = performance.now();
    const dpr = window.devicePixelRatio || 1;
    g = ctx;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (!state.image) return;
    // Everything but the selected polygon and the live overlays lies on a cached layer, drawn
    // again only when the view, the shapes or the selection change: dragging a vertex among
    // 1,000 polygons repaints one polygon per frame, not 1,000.
    const key = layerKey();
    if (!state.options.layerCache) {
      ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
      drawBase();
      state.renderStats.full += 1;
    } else {
      if (layer.key !== key) {
        if (layer.canvas.width !== canvas.width || layer.canvas.height !== canvas.height) {
          layer.canvas.width = canvas.width;
          layer.canvas.height = canvas.height;
        }
        g = layer.ctx;
        g.setTransform(1, 0, 0, 1, 0, 0);
        g.clearRect(0, 0, layer.canvas.width, layer.canvas.height);
        g.setTransform(dpr, 0, 0, dpr, 0, 0);
        drawBase();
        g = ctx;
        layer.key = key;
        state.renderStats.full += 1;
      }
      ctx.drawImage(layer.canvas, 0, 0);
    }
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    drawOverlays();
    const ms = performance.now() - t0;
    const st = state.renderStats;
    st.frames += 1;
    st.lastMs = ms;
    st.totalMs += ms;
    st.maxMs = Math.max(st.maxMs, ms);
  }

  function layerKey() {
    const v = state.view;
    return [
      canvas.width, canvas.height, v.scale, v.ox, v.oy, state.shapesVersion, state.selected,
      [...state.hidden].join(","), state.viewMode, !!state.depthImage, state.proposals.length,
      state.currentId,
    ].join("|");
  }

  function drawBase() {
    const v = state.view;
    g.imageSmoothingEnabled = v.scale < 3;
    const x = v.ox - 0.5 * v.scale;
    const y = v.oy - 0.5 * v.scale;
    const w = state.width * v.scale;
    const h = state.height * v.scale;
    const depth = state.depthImage;
    if (state.viewMode === "depth" && depth) {
      g.drawImage(depth, x, y, w, h);
    } else {
      g.drawImage(state.image, x, y, w, h);
      if (state.viewMode === "blend" && depth) {
        g.globalAlpha = 0.5;
        g.drawImage(depth, x, y, w, h);
        g.globalAlpha = 1;
      }
    }
    const visible = [];
    state.shapes.forEach((s, i) => {
      if (i !== state.selected && visibleShape(i)) {
        drawShape(s);
        visible.push(s);
      }
    });
    state.proposals.forEach((s) => {
      if (!state.hidden.has(s.label)) drawShape(s, { proposal: true });
    });
    // Name tags help with a few dozen polygons; with hundreds they only hide the image.
    if (visible.length <= TAG_LIMIT) {
      state.tagsTaken = [];
      visible.forEach((s) => drawTag(s, state.tagsTaken));
    } else state.tagsTaken = [];
  }

  function drawOverlays() {
    if (state.selected >= 0 && state.selected < state.shapes.length && visibleShape(state.selected)) {
      const s = state.shapes[state.selected];
      drawShape(s, { selected: true });
      drawTag(s, state.tagsTaken.slice());
      drawVertices(s, state.selectedVertex);
    }
    if (state.drawing) drawInProgress();
    if (state.assist) drawAssist();
    if (state.drag && state.drag.type === "box") drawBox(state.drag.start, state.drag.end);
    if (state.mode === "brush") drawBrush();
  }

  function drawBox(a, b) {
    if (!a || !b) return;
    const [x0, y0] = toScreen(a);
    const [x1, y1] = toScreen(b);
    g.setLineDash([5, 4]);
    g.lineWidth = 1.5;
    g.strokeStyle = "#fff";
    g.strokeRect(Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0), Math.abs(y1 - y0));
    g.setLineDash([]);
  }

  function drawAssist() {
    const a = state.assist;
    const [x, y, w, h] = a.box;
    drawBox([x, y], [x + w, y + h]);
    const dot = (p, colour) => {
      const [sx, sy] = toScreen(p);
      g.beginPath();
      g.arc(sx, sy, 5, 0, 2 * Math.PI);
      g.fillStyle = colour;
      g.fill();
      g.lineWidth = 1.5;
      g.strokeStyle = "#000";
      g.stroke();
    };
    a.positive.forEach((p) => dot(p, "#3ddc84"));
    a.negative.forEach((p) => dot(p, "#ff4d4d"));
  }

  function drawBrush() {
    const d = state.drag;
    const r = state.brushRadius * state.view.scale;
    if (d && d.type === "brush") {
      g.fillStyle = d.erase ? "rgba(0, 0, 0, 0.45)" : typeColour(d.label, 0.45);
      for (const p of d.path) {
        const [sx, sy] = toScreen(p);
        g.beginPath();
        g.arc(sx, sy, r, 0, 2 * Math.PI);
        g.fill();
      }
    }
    if (state.mouse) {
      const [sx, sy] = toScreen(state.mouse);
      g.beginPath();
      g.arc(sx, sy, r, 0, 2 * Math.PI);
      g.lineWidth = 1.5;
      g.strokeStyle = state.shiftDown ? "#ff4d4d" : "#fff";
      g.stroke();
    }
  }

  function drawInProgress() {
    const label = state.types[state.typeIndex].name;
    const pts = state.drawing.map(toScreen);
    g.beginPath();
    pts.forEach((p, k) => (k === 0 ? g.moveTo(p[0], p[1]) : g.lineTo(p[0], p[1])));
    if (state.mouse) {
      const m = toScreen(clampPoint(state.mouse));
      g.lineTo(m[0], m[1]);
    }
    g.lineWidth = 2;
    g.strokeStyle = typeColour(label, 1);
    g.stroke();
    pts.forEach((p, k) => {
      const closing = k === 0 && pts.length >= 3 && state.mouse && dist(toScreen(state.mouse), p) <= VERTEX_HIT_PX;
      g.fillStyle = closing ? "#fff" : typeColour(label, 1);
      const r = k === 0 ? 5 : 3;
      g.fillRect(p[0] - r, p[1] - r, 2 * r, 2 * r);
    });
  }

  // ---------------------------------------------------------------- editing
  const snapshot = () => JSON.stringify(state.shapes);

  function editable() {
    if (state.readOnly) {
      setStatus("this image's labels could not be opened; nothing is saved (see the message above)", "error");
      return false;
    }
    return !!state.image;
  }

  function recordUndo(before) {
    state.undo.push(before);
    let chars = state.undo.reduce((n, x) => n + x.length, 0);
    while (state.undo.length > 1 && (state.undo.length > HISTORY_LIMIT || chars > HISTORY_CHARS)) {
      chars -= state.undo.shift().length;
    }
    state.redo = [];
  }

  function changed() {
    state.dirty = true;
    state.changes += 1;
    state.shapesVersion += 1;
    // Editing an image put back in the queue takes it out again.
    if (state.docBase && state.docBase.flags && state.docBase.flags.review === "todo") {
      delete state.docBase.flags.review;
    }
    renderShapeList();
    requestRender();
    scheduleSave();
  }

  function mutate(fn) {
    // Every change to the shapes goes through here: one undo step, then an autosave.
    if (!editable()) return;
    const before = snapshot();
    fn();
    recordUndo(before);
    changed();
  }

  function newShape(label, points) {
    return { label, points, group_id: null, description: "", shape_type: "polygon", flags: {} };
  }

  function closeDrawing() {
    if (!state.drawing) return;
    if (state.drawing.length < 3) {
      setStatus("a polygon needs at least 3 points (Esc cancels)", "error");
      return;
    }
    const points = state.drawing;
    state.drawing = null;
    mutate(() => {
      state.shapes.push(newShape(state.types[state.typeIndex].name, points));
    });
    state.selected = -1;
  }

  function cancelDrawing() {
    if (state.drawing) {
      state.drawing = null;
      requestRender();
      return true;
    }
    return false;
  }

  function deleteSelection() {
    const i = state.selected;
    if (i < 0) return;
    const s = state.shapes[i];
    const min = POLY_MIN_POINTS[s.shape_type || "polygon"];
    if (state.selectedVertex >= 0 && min !== undefined && s.points.length > min) {
      const k = state.selectedVertex;
      mutate(() => s.points.splice(k, 1));
      state.selectedVertex = -1;
    } else {
      mutate(() => state.shapes.splice(i, 1));
      state.selected = -1;
      state.selectedVertex = -1;
    }
  }

  function chooseType(index) {
    state.typeIndex = index;
    const i = state.selected;
    if (i >= 0 && state.shapes[i].label !== state.types[index].name) {
      mutate(() => (state.shapes[i].label = state.types[index].name));
    }
    renderPalette();
    requestRender();
  }

  function undo() {
    if (state.drawing) {
      state.drawing.pop();
      if (state.drawing.length === 0) state.drawing = null;
      requestRender();
      return;
    }
    if (!state.undo.length || !editable()) return;
    state.redo.push(snapshot());
    state.shapes = JSON.parse(state.undo.pop());
    state.selected = -1;
    state.selectedVertex = -1;
    changed();
  }

  function redo() {
    if (!state.redo.length || !editable()) return;
    state.undo.push(snapshot());
    state.shapes = JSON.parse(state.redo.pop());
    state.selected = -1;
    state.selectedVertex = -1;
    changed();
  }

  function select(i) {
    state.selected = i;
    state.selectedVertex = -1;
    if (i >= 0) {
      const k = state.types.findIndex((t) => t.name === state.shapes[i].label);
      if (k >= 0) state.typeIndex = k;
    }
    renderPalette();
    // Only the highlight moves: rebuilding a list of 1,000 polygons per click is not needed.
    const items = $("shape-list").children;
    if (items.length === state.shapes.length) {
      for (let k = 0; k < items.length; k++) items[k].classList.toggle("selected", k === i);
      if (i >= 0 && items[i]) items[i].scrollIntoView({ block: "nearest" });
    } else renderShapeList();
    requestRender();
  }

  function setMode(mode) {
    if (mode !== "assist") endAssist();
    state.mode = mode;
    if (mode !== "draw") cancelDrawing();
    canvas.className = mode;
    for (const m of ["draw", "edit", "assist", "brush"]) $(`mode-${m}`).classList.toggle("active", mode === m);
    if (mode === "assist") setStatus("drag a box around the object (then click to refine: Shift+click marks background)");
    if (mode === "brush") {
      setStatus(
        state.selected >= 0
          ? `brush ${state.brushRadius} px: drag to add to the selected polygon, Shift+drag to erase, [ ] resize`
          : "brush: select a polygon first (click it), then drag to add, Shift+drag to erase",
      );
    }
    requestRender();
  }

  // ---------------------------------------------------------------- second type, relabel
  function duplicateSelected(typeIndex) {
    // Overlaps are the point of GTD: the same region as another grasp type, one key away.
    const i = state.selected;
    if (i < 0 || !editable()) {
      if (i < 0) setStatus("select a polygon to duplicate", "error");
      return;
    }
    const s = state.shapes[i];
    const from = state.types.findIndex((t) => t.name === s.label);
    const k = typeIndex === undefined ? (from + 1) % state.types.length : typeIndex;
    const copy = JSON.parse(JSON.stringify(s));
    copy.label = state.types[k].name;
    mutate(() => state.shapes.push(copy));
    select(state.shapes.length - 1);
    setStatus(`duplicated as ${copy.label}; 1-6 picks another type`, "ok");
  }

  // ---------------------------------------------------------------- assisted polygons
  function assistUsesModel() {
    return !!(state.config && state.config.assist_types && $("assist-model").checked);
  }

  function startAssist(box) {
    state.assist = {
      box,
      positive: [],
      negative: [],
      shape: null,
      label: state.types[state.typeIndex].name,
      type: assistUsesModel() ? state.types[state.typeIndex].name : null,
    };
    requestAssist();
  }

  function endAssist() {
    if (!state.assist) return false;
    state.assist = null;
    requestRender();
    return true;
  }

  async function requestAssist() {
    const a = state.assist;
    if (!a || !state.currentId) return;
    const id = state.currentId;
    const seq = ++state.assistSeq;
    const body = { box: a.box, positive: a.positive, negative: a.negative };
    if (a.type) body.type = a.type;
    setStatus(a.type ? `finding ${a.type} in the box…` : "finding the object in the box…");
    state.assistPending = true;
    try {
      const r = await api(idUrl("/api/assist/", id), {
        method: "POST",
        headers: { "Content-Type": "application/json" },
        body: JSON.stringify(body),
      });
      if (seq !== state.assistSeq || state.currentId !== id || state.assist !== a) return;
      let i = a.shape ? state.shapes.indexOf(a.shape) : -1;
      mutate(() => {
        if (i >= 0) state.shapes[i].points = r.points;
        else {
          a.shape = newShape(a.label, r.points);
          state.shapes.push(a.shape);
          i = state.shapes.length - 1;
        }
      });
      select(i);
      setStatus(
        `assisted ${a.label}: ${r.points.length} points. Click the object to add it, Shift+click background; Enter keeps it`,
        "ok",
      );
    } catch (err) {
      if (seq === state.assistSeq) setStatus(`assist: ${err.message}`, "error");
    } finally {
      if (seq === state.assistSeq) state.assistPending = false;
    }
  }

  function onAssistDown(e, p) {
    if (!editable()) return;
    state.drag = { type: "box", start: clampPoint(p), end: clampPoint(p), shift: e.shiftKey };
  }

  function finishBox(d) {
    const [ax, ay] = d.start;
    const [bx, by] = d.end;
    const moved = Math.hypot(bx - ax, by - ay) * state.view.scale >= DRAG_PX;
    if (moved) {
      startAssist([Math.min(ax, bx), Math.min(ay, by), Math.abs(bx - ax), Math.abs(by - ay)]);
    } else if (state.assist) {
      (d.shift ? state.assist.negative : state.assist.positive).push(d.start);
      requestAssist();
    } else {
      setStatus("drag a box around the object", "error");
    }
    requestRender();
  }

  // ---------------------------------------------------------------- brush
  function onBrushDown(e, p) {
    if (!editable()) return;
    const i = state.selected;
    if (i < 0) {
      setStatus("brush: select a polygon first (click it), then drag", "error");
      const hits = hitShapes(p);
      if (hits.length) select(hits[0]);
      return;
    }
    state.drag = {
      type: "brush",
      erase: e.shiftKey,
      path: [clampPoint(p)],
      shape: state.shapes[i],
      label: state.shapes[i].label,
    };
    requestRender();
  }

  async function finishBrush(d) {
    const id = state.currentId;
    const s = d.shape;
    const body = {
      points: s.points,
      shape_type: s.shape_type || "polygon",
      strokes: [{ radius: state.brushRadius, erase: d.erase, path: d.path }],
    };
    setStatus(d.erase ? "erasing…" : "painting…");
    state.brushPending += 1;
    try {
      const r = await api(idUrl("/api/brush/", id), {
        method: "POST",
        headers: { "Content-Type": "application/json" },
        body: JSON.stringify(body),
      });
      const i = state.shapes.indexOf(s);
      if (state.currentId !== id || i < 0) return;
      const pieces = r.polygons.map((points) => Object.assign(JSON.parse(JSON.stringify(s)), { points, shape_type: "polygon" }));
      mutate(() => state.shapes.splice(i, 1, ...pieces));
      select(pieces.length ? i : -1);
      setStatus(
        pieces.length ? `${s.label}: ${pieces.map((x) => x.points.length).join(" + ")} points` : `${s.label} erased`,
        "ok",
      );
    } catch (err) {
      setStatus(`brush: ${err.message}`, "error");
    } finally {
      state.brushPending -= 1;
    }
    requestRender();
  }

  function resizeBrush(factor) {
    state.brushRadius = Math.min(200, Math.max(1, Math.round(state.brushRadius * factor * 2) / 2));
    setStatus(`brush radius ${state.brushRadius} px`);
    requestRender();
  }

  // ---------------------------------------------------------------- depth view
  async function cycleView() {
    if (!state.hasDepth) {
      setStatus("this image has no depth/ID.png", "error");
      return;
    }
    const next = VIEW_MODES[(VIEW_MODES.indexOf(state.viewMode) + 1) % VIEW_MODES.length];
    if (next !== "rgb" && !state.depthImage) {
      const id = state.currentId;
      try {
        const img = await loadImageElement(idUrl("/api/depth/", id));
        if (state.currentId !== id) return;
        state.depthImage = img;
      } catch (err) {
        setStatus(`depth: ${err.message}`, "error");
        return;
      }
    }
    state.viewMode = next;
    renderViewButton();
    requestRender();
  }

  function renderViewButton() {
    const b = $("view-mode");
    b.textContent = { rgb: "RGB", depth: "Depth", blend: "Blend" }[state.viewMode];
    b.disabled = !state.hasDepth;
    b.title = state.hasDepth ? "RGB / depth / blend (V)" : "this image has no depth/ID.png";
  }

  // ---------------------------------------------------------------- review
  function setReview(value) {
    if (!REVIEW_STATES.includes(value) || !editable()) {
      $("review").value = state.status;
      return;
    }
    state.docBase.flags = Object.assign({}, state.docBase.flags || {}, { review: value });
    state.status = value;
    state.dirty = true;
    state.changes += 1;
    const entry = state.images.find((x) => x.id === state.currentId);
    if (entry) entry.status = value;
    renderList();
    saveNow();
  }

  // ---------------------------------------------------------------- mouse
  function screenOf(e) {
    const rect = canvas.getBoundingClientRect();
    return [e.clientX - rect.left, e.clientY - rect.top];
  }

  function onMouseDown(e) {
    if (!state.image) return;
    canvas.focus();
    const screen = screenOf(e);
    const p = clientToImage(e.clientX, e.clientY);
    if (e.button === 1 || e.button === 2 || (e.button === 0 && state.spaceDown)) {
      state.drag = { type: "pan", last: screen };
      canvas.classList.add("panning");
      e.preventDefault();
      return;
    }
    if (e.button !== 0) return;
    if (state.mode === "draw") onDrawClick(e, p);
    else if (state.mode === "assist") onAssistDown(e, p);
    else if (state.mode === "brush") onBrushDown(e, p);
    else onEditDown(e, p, screen);
  }

  function onDrawClick(e, p) {
    if (!editable()) return;
    if (e.detail >= 2) {
      // The second press of a double-click closes the polygon (and starts none after a close).
      if (state.drawing) closeDrawing();
      return;
    }
    const q = clampPoint(p);
    if (!state.drawing) {
      state.drawing = [q];
      state.selected = -1;
      requestRender();
      return;
    }
    const first = state.drawing[0];
    if (state.drawing.length >= 3 && dist(first, p) * state.view.scale <= VERTEX_HIT_PX) {
      closeDrawing();
      return;
    }
    const last = state.drawing[state.drawing.length - 1];
    if (dist(last, q) * state.view.scale > SAME_POINT_PX) state.drawing.push(q);
    requestRender();
  }

  function onEditDown(e, p, screen) {
    const vertex = hitVertex(p);
    if (vertex && !state.readOnly) {
      const s = state.shapes[vertex.shape];
      if (e.shiftKey) {
        const min = POLY_MIN_POINTS[s.shape_type || "polygon"];
        if (min !== undefined && s.points.length > min) {
          mutate(() => s.points.splice(vertex.vertex, 1));
        } else {
          setStatus(`a ${s.shape_type || "polygon"} keeps at least ${min || s.points.length} points`, "error");
        }
        select(vertex.shape);
        return;
      }
      select(vertex.shape);
      state.selectedVertex = vertex.vertex;
      state.drag = { type: "vertex", before: snapshot(), moved: false };
      requestRender();
      return;
    }
    const edge = hitEdge(p);
    if (edge && !state.readOnly) {
      // Clicking an edge inserts a vertex there, ready to drag (one undo step).
      const before = snapshot();
      state.shapes[edge.shape].points.splice(edge.index, 0, clampPoint(edge.point));
      state.selectedVertex = edge.index;
      state.drag = { type: "vertex", before, moved: true };
      requestRender();
      return;
    }
    const hits = hitShapes(p);
    if (hits.length) {
      const at = hits.indexOf(state.selected);
      const cycle = at >= 0 && hits.length > 1;
      if (at < 0) select(hits[0]);
      state.drag = {
        type: "move",
        start: p,
        before: snapshot(),
        original: state.shapes[state.selected].points.map((q) => q.slice()),
        moved: false,
        next: cycle ? hits[(at + 1) % hits.length] : -1,
      };
      return;
    }
    select(-1);
    state.drag = { type: "pan", last: screen };
    canvas.classList.add("panning");
  }

  function onMouseMove(e) {
    if (!state.image) return;
    const p = clientToImage(e.clientX, e.clientY);
    state.mouse = p;
    $("cursor").textContent = `x ${p[0].toFixed(1)}  y ${p[1].toFixed(1)}`;
    const d = state.drag;
    if (d && d.type === "box") {
      d.end = clampPoint(p);
    } else if (d && d.type === "brush") {
      const q = clampPoint(p);
      const last = d.path[d.path.length - 1];
      if (dist(q, last) >= Math.max(0.5, state.brushRadius / 3)) d.path.push(q);
    } else if (d && d.type === "pan") {
      const screen = screenOf(e);
      state.view.ox += screen[0] - d.last[0];
      state.view.oy += screen[1] - d.last[1];
      d.last = screen;
    } else if (d && d.type === "vertex") {
      const s = state.shapes[state.selected];
      s.points[state.selectedVertex] = clampPoint(p);
      d.moved = true;
    } else if (d && d.type === "move" && !state.readOnly) {
      let dx = p[0] - d.start[0];
      let dy = p[1] - d.start[1];
      if (Math.hypot(dx, dy) * state.view.scale < 2 && !d.moved) return;
      // Keep the whole polygon inside the image.
      const xs = d.original.map((q) => q[0]);
      const ys = d.original.map((q) => q[1]);
      dx = Math.min(Math.max(dx, -Math.min(...xs)), state.width - 1 - Math.max(...xs));
      dy = Math.min(Math.max(dy, -Math.min(...ys)), state.height - 1 - Math.max(...ys));
      state.shapes[state.selected].points = d.original.map((q) => clampPoint([q[0] + dx, q[1] + dy]));
      d.moved = true;
    }
    requestRender();
  }

  function onMouseUp() {
    const d = state.drag;
    state.drag = null;
    canvas.classList.remove("panning");
    if (!d) return;
    if (d.type === "box") finishBox(d);
    else if (d.type === "brush") finishBrush(d);
    else if ((d.type === "vertex" || d.type === "move") && d.moved) {
      recordUndo(d.before);
      changed();
    } else if (d.type === "move" && d.next >= 0) {
      select(d.next); // clicking again on overlapping polygons walks down through them
    }
  }

  function onWheel(e) {
    e.preventDefault();
    zoomAt(screenOf(e), Math.exp(-e.deltaY * 0.0015));
  }

  // ---------------------------------------------------------------- keys
  function onKeyDown(e) {
    const tag = e.target && e.target.tagName;
    // Typing goes to text fields; a ticked checkbox (palette, "model") keeps the keys working.
    const typing = tag === "SELECT" || tag === "TEXTAREA" || (tag === "INPUT" && e.target.type !== "checkbox");
    if (typing) {
      if (e.key === "Escape") e.target.blur();
      return;
    }
    const help = $("help");
    if (!help.hidden) {
      if (e.key === "Escape" || e.key === "h" || e.key === "H" || e.key === "?") {
        help.hidden = true;
        e.preventDefault();
      }
      return;
    }
    const ctrl = e.ctrlKey || e.metaKey;
    const key = e.key.length === 1 ? e.key.toLowerCase() : e.key;
    if (key === "Shift") {
      state.shiftDown = true;
      if (state.mode === "brush") requestRender();
      return;
    }
    if (ctrl) {
      if (key === "z" && e.shiftKey) redo();
      else if (key === "z") undo();
      else if (key === "y") redo();
      else if (key === "s") saveNow();
      else if (key === "b") setMode("assist");
      else if (key === "d") duplicateSelected();
      else return;
      e.preventDefault();
      return;
    }
    if (e.altKey) return;
    const digit = /^Digit([1-9])$/.exec(e.code || "");
    if (e.shiftKey && digit && Number(digit[1]) <= state.types.length) {
      duplicateSelected(Number(digit[1]) - 1); // Shift+1-6: the selected region again, as that type
    } else if (/^[1-9]$/.test(key) && Number(key) <= state.types.length) {
      chooseType(Number(key) - 1);
    } else if (key === "n") setMode("draw");
    else if (key === "e") setMode("edit");
    else if (key === "b") setMode(state.mode === "brush" ? "edit" : "brush");
    else if (key === "[") resizeBrush(0.8);
    else if (key === "]") resizeBrush(1.25);
    else if (key === "v") cycleView();
    else if (key === "Enter") {
      if (state.assist) {
        endAssist();
        setMode("edit");
      } else closeDrawing();
    } else if (key === "Escape") {
      if (endAssist()) setMode("edit");
      else if (!cancelDrawing()) select(-1);
    } else if (key === "Delete" || key === "Backspace") deleteSelection();
    else if (key === "d") step(1);
    else if (key === "a") step(-1);
    else if (key === "f") fitView();
    else if (key === "+" || key === "=") zoomAt(canvasCentre(), 1.25);
    else if (key === "-") zoomAt(canvasCentre(), 0.8);
    else if (key === "h" || key === "?") help.hidden = false;
    else if (key === "p") preannotate();
    else if (key === " ") state.spaceDown = true;
    else return;
    e.preventDefault();
  }

  function onKeyUp(e) {
    if (e.key === " ") state.spaceDown = false;
    if (e.key === "Shift") {
      state.shiftDown = false;
      if (state.mode === "brush") requestRender();
    }
  }

  // ---------------------------------------------------------------- saving
  function buildDoc() {
    return Object.assign({}, state.docBase, {
      shapes: state.shapes,
      imageHeight: state.height,
      imageWidth: state.width,
    });
  }

  function scheduleSave() {
    if (state.readOnly) return;
    clearTimeout(state.saveTimer);
    state.saveTimer = setTimeout(() => saveNow(), AUTOSAVE_MS);
  }

  function saveNow() {
    clearTimeout(state.saveTimer);
    state.saveTimer = null;
    if (state.readOnly || !state.currentId) return Promise.resolve();
    if (state.saving) {
      state.savePending = true;
      return state.saving;
    }
    const id = state.currentId;
    const changesAtSend = state.changes;
    const body = JSON.stringify(buildDoc());
    const replace = state.replace;
    state.saving = (async () => {
      setStatus("saving…");
      try {
        const url = idUrl("/api/labels/", id) + (replace ? "?replace=1" : "");
        const r = await api(url, {
          method: "PUT",
          headers: { "Content-Type": "application/json" },
          body,
        });
        if (state.currentId === id && state.changes === changesAtSend) state.dirty = false;
        if (state.currentId === id) {
          state.replace = false;
          state.status = r.status;
          $("review").value = r.status;
        }
        const entry = state.images.find((x) => x.id === id);
        if (entry && (!entry.labelled || entry.status !== r.status || entry.problem)) {
          entry.labelled = true;
          entry.status = r.status;
          delete entry.problem;
          renderList();
        }
        state.saveCount += 1;
        state.lastError = null;
        setStatus(`saved ${r.shapes} polygon${r.shapes === 1 ? "" : "s"}`, "ok");
      } catch (err) {
        state.lastError = err.message;
        setStatus(`not saved: ${err.message}`, "error");
      } finally {
        state.saving = null;
      }
      if (state.savePending) {
        state.savePending = false;
        await saveNow();
      }
    })();
    return state.saving;
  }

  async function flushSave() {
    if (state.saveTimer || (state.dirty && !state.saving && !state.lastError)) await saveNow();
    while (state.saving) await state.saving;
  }

  // ---------------------------------------------------------------- pre-annotation
  async function preannotate() {
    if (!state.config || !state.config.preannotate || !state.currentId || !editable()) return;
    const id = state.currentId;
    setStatus("predicting…");
    try {
      const r = await api(idUrl("/api/preannotate/", id), {
        method: "POST",
        headers: { "Content-Type": "application/json" },
        body: "{}",
      });
      if (state.currentId !== id) return;
      state.proposals = r.shapes;
      setStatus(`${r.shapes.length} proposals: accept, then edit, or discard`, "ok");
    } catch (err) {
      setStatus(`pre-annotation failed: ${err.message}`, "error");
    }
    renderProposals();
    requestRender();
  }

  function renderProposals() {
    const n = state.proposals.length;
    $("proposals").hidden = n === 0;
    $("proposal-count").textContent = `${n} proposed`;
  }

  function acceptProposals() {
    if (!state.proposals.length) return;
    const accepted = state.proposals;
    state.proposals = [];
    mutate(() => state.shapes.push(...accepted));
    renderProposals();
  }

  function discardProposals() {
    state.proposals = [];
    renderProposals();
    requestRender();
  }

  function replaceBrokenFile() {
    // The server keeps a label file that does not open unless asked: this is the asking.
    if (!state.readOnly || !state.image) return;
    const ok = window.confirm(
      `labels/${state.currentId}.json does not open. Start from an empty document and replace it on the next save?`,
    );
    if (!ok) return;
    state.readOnly = false;
    state.replace = true;
    state.docBase = {
      version: "5.5.0",
      flags: {},
      imagePath: "",
      imageData: null,
      imageHeight: state.height,
      imageWidth: state.width,
    };
    state.shapes = [];
    $("replace-file").hidden = true;
    $("review").disabled = false;
    setStatus("draw, then the broken file is replaced on the next save", "error");
    state.shapesVersion += 1;
    renderShapeList();
    requestRender();
  }

  // ---------------------------------------------------------------- images
  function loadImageElement(src) {
    return new Promise((resolve, reject) => {
      const img = new Image();
      img.onload = () => resolve(img);
      img.onerror = () => reject(new Error("the image could not be decoded"));
      img.src = src;
    });
  }

  async function openImage(id) {
    const seq = ++state.openSeq;
    await flushSave();
    if (seq !== state.openSeq) return;
    let data = null;
    let loadError = null;
    try {
      data = await api(idUrl("/api/labels/", id));
    } catch (err) {
      loadError = err;
    }
    let img;
    try {
      img = await loadImageElement(idUrl("/api/image/", id));
    } catch (err) {
      if (seq === state.openSeq) setStatus(`${id}: ${err.message}`, "error");
      return;
    }
    if (seq !== state.openSeq) return;
    state.currentId = id;
    state.image = img;
    state.width = data ? data.width : img.naturalWidth;
    state.height = data ? data.height : img.naturalHeight;
    state.readOnly = !!loadError;
    state.replace = false;
    state.docBase = data ? Object.assign({}, data.doc, { shapes: undefined }) : null;
    if (state.docBase) delete state.docBase.shapes;
    state.shapes = data ? data.doc.shapes : [];
    state.status = data ? data.status : "labelled";
    state.hasDepth = !!(data && data.depth);
    state.depthImage = null;
    if (!state.hasDepth) state.viewMode = "rgb";
    else if (state.viewMode !== "rgb") {
      // Keep the chosen view from image to image.
      const wanted = state.viewMode;
      state.viewMode = "rgb";
      loadImageElement(idUrl("/api/depth/", id)).then((d) => {
        if (state.currentId !== id) return;
        state.depthImage = d;
        state.viewMode = wanted;
        renderViewButton();
        requestRender();
      }, () => {});
    }
    state.assist = null;
    state.shapesVersion += 1;
    $("review").value = state.status;
    $("review").disabled = !!loadError;
    $("replace-file").hidden = !loadError || !(loadError.status === 422 || loadError.status === 413);
    renderViewButton();
    state.undo = [];
    state.redo = [];
    state.drawing = null;
    state.proposals = [];
    state.selected = -1;
    state.selectedVertex = -1;
    state.dirty = false;
    state.lastError = null;
    history.replaceState(null, "", `#${encodeURIComponent(id)}`);
    $("image-name").textContent = `${id}  ${state.width}×${state.height}`;
    if (loadError) setStatus(loadError.message, "error");
    else if (data.mask_without_labels) {
      setStatus("this image has a mask PNG but no labels: saving replaces the mask with one made from the polygons", "error");
    } else setStatus(data.exists ? `${state.shapes.length} polygons` : "no labels yet");
    renderList();
    renderShapeList();
    renderProposals();
    fitView();
  }

  function step(delta) {
    const ids = state.visibleIds;
    if (!ids.length) return;
    const at = ids.indexOf(state.currentId);
    const next = at < 0 ? 0 : Math.min(Math.max(at + delta, 0), ids.length - 1);
    if (ids[next] !== state.currentId) openImage(ids[next]);
  }

  // ---------------------------------------------------------------- panels
  function renderList() {
    const text = $("filter-text").value.trim().toLowerCase();
    const status = $("filter-status").value;
    const list = $("image-list");
    list.textContent = "";
    const counts = { todo: 0, labelled: 0, needs_review: 0, accepted: 0 };
    for (const x of state.images) counts[x.status] = (counts[x.status] || 0) + 1;
    const done = state.images.length - counts.todo;
    $("progress-text").textContent = `${done} / ${state.images.length} labelled, ${counts.accepted} accepted`;
    $("progress-bar").max = Math.max(1, state.images.length);
    $("progress-bar").value = done;
    $("progress-accepted").max = Math.max(1, state.images.length);
    $("progress-accepted").value = counts.accepted;
    for (const opt of $("filter-status").options) {
      const n = opt.value === "all" ? state.images.length : counts[opt.value] || 0;
      opt.textContent = `${opt.dataset.name || opt.value.replace("_", " ")} (${n})`;
    }
    state.visibleIds = [];
    for (const entry of state.images) {
      if (text && !entry.id.toLowerCase().includes(text)) continue;
      if (status !== "all" && entry.status !== status) continue;
      state.visibleIds.push(entry.id);
      const li = document.createElement("li");
      li.dataset.id = entry.id;
      li.dataset.status = entry.status;
      li.title = entry.problem ? `${entry.file}: ${entry.problem}` : `${entry.file}: ${entry.status.replace("_", " ")}`;
      li.classList.toggle("labelled", entry.status !== "todo");
      li.classList.toggle("problem", !!entry.problem);
      li.classList.toggle("current", entry.id === state.currentId);
      const dot = document.createElement("span");
      dot.className = "dot";
      const name = document.createElement("span");
      name.textContent = entry.id;
      li.append(dot, name);
      li.addEventListener("click", () => openImage(entry.id));
      list.append(li);
    }
    const current = list.querySelector("li.current");
    if (current) current.scrollIntoView({ block: "nearest" });
  }

  function renderPalette() {
    const palette = $("palette");
    palette.textContent = "";
    state.types.forEach((t, i) => {
      const el = document.createElement("div");
      el.className = "type";
      el.dataset.type = t.name;
      el.title = `${t.description} (key ${i + 1})`;
      el.classList.toggle("active", i === state.typeIndex);
      el.classList.toggle("hidden-type", state.hidden.has(t.name));
      el.setAttribute("role", "radio");
      el.setAttribute("aria-checked", String(i === state.typeIndex));
      const visible = document.createElement("input");
      visible.type = "checkbox";
      visible.checked = !state.hidden.has(t.name);
      visible.title = "show this type";
      visible.addEventListener("click", (e) => e.stopPropagation());
      visible.addEventListener("change", () => {
        if (visible.checked) state.hidden.delete(t.name);
        else state.hidden.add(t.name);
        if (state.selected >= 0 && !visibleShape(state.selected)) state.selected = -1;
        renderPalette();
        renderShapeList();
        requestRender();
      });
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.backgroundColor = `rgb(${t.colour.join(",")})`;
      const name = document.createElement("span");
      name.className = "name";
      name.textContent = `${i + 1} ${t.name}`;
      el.append(visible, swatch, name);
      el.addEventListener("click", () => chooseType(i));
      palette.append(el);
    });
  }

  function renderShapeList() {
    const list = $("shape-list");
    list.textContent = "";
    $("shape-count").textContent = String(state.shapes.length);
    state.shapes.forEach((s, i) => {
      const li = document.createElement("li");
      li.dataset.label = s.label;
      li.classList.toggle("selected", i === state.selected);
      if (!visibleShape(i)) li.style.opacity = "0.4";
      const swatch = document.createElement("span");
      swatch.className = "swatch";
      swatch.style.backgroundColor = typeColour(s.label, 1);
      const name = document.createElement("span");
      name.className = "label";
      name.textContent = s.label;
      const pts = document.createElement("span");
      pts.className = "pts";
      pts.textContent = `${s.points.length} pts`;
      li.append(swatch, name, pts);
      li.addEventListener("click", () => {
        setMode("edit");
        select(i);
      });
      list.append(li);
    });
    $("undo").disabled = !state.undo.length && !state.drawing;
    $("redo").disabled = !state.redo.length;
  }

  // ---------------------------------------------------------------- start
  function bindControls() {
    canvas.tabIndex = 0;
    canvas.addEventListener("mousedown", onMouseDown);
    window.addEventListener("mousemove", onMouseMove);
    window.addEventListener("mouseup", onMouseUp);
    canvas.addEventListener("wheel", onWheel, { passive: false });
    canvas.addEventListener("contextmenu", (e) => e.preventDefault());
    window.addEventListener("keydown", onKeyDown);
    window.addEventListener("keyup", onKeyUp);
    window.addEventListener("resize", resizeCanvas);
    window.addEventListener("beforeunload", (e) => {
      if (state.dirty || state.saving) {
        saveNow();
        e.preventDefault();
        e.returnValue = "";
      }
    });
    $("filter-text").addEventListener("input", renderList);
    $("filter-status").addEventListener("change", renderList);
    $("mode-draw").addEventListener("click", () => setMode("draw"));
    $("mode-edit").addEventListener("click", () => setMode("edit"));
    $("mode-assist").addEventListener("click", () => setMode("assist"));
    $("mode-brush").addEventListener("click", () => setMode("brush"));
    $("duplicate").addEventListener("click", () => duplicateSelected());
    $("view-mode").addEventListener("click", cycleView);
    $("review").addEventListener("change", () => setReview($("review").value));
    $("replace-file").addEventListener("click", replaceBrokenFile);
    $("undo").addEventListener("click", undo);
    $("redo").addEventListener("click", redo);
    $("delete").addEventListener("click", deleteSelection);
    $("save").addEventListener("click", () => saveNow());
    $("preannotate").addEventListener("click", preannotate);
    $("accept-proposals").addEventListener("click", acceptProposals);
    $("discard-proposals").addEventListener("click", discardProposals);
    $("help-button").addEventListener("click", () => ($("help").hidden = false));
    $("help-close").addEventListener("click", () => ($("help").hidden = true));
    $("help").addEventListener("click", (e) => {
      if (e.target === $("help")) $("help").hidden = true;
    });
  }

  async function start() {
    bindControls();
    resizeCanvas();
    setMode("draw");
    try {
      state.config = await api("/api/config");
      state.types = state.config.types;
      $("root-name").textContent = state.config.root;
      $("pre-group").hidden = !state.config.preannotate;
      $("assist-model-label").hidden = !state.config.assist_types;
      renderPalette();
      state.images = (await api("/api/images")).images;
      renderList();
      if (!state.images.length) {
        setStatus("no images in images/", "error");
        return;
      }
      const wanted = decodeURIComponent(location.hash.slice(1));
      const first = state.images.find((x) => x.id === wanted) || state.images.find((x) => !x.labelled) || state.images[0];
      await openImage(first.id);
    } catch (err) {
      setStatus(err.message, "error");
    }
  }

  // For tests and scripting: the state and a few helpers (image <-> client coordinates).
  window.gtdAnnotate = {
    state,
    ready: null,
    openImage,
    flushSave,
    saveNow,
    fitView,
    render,
    setView(scale, ox, oy) {
      state.view = { scale, ox, oy };
      requestRender();
    },
    imageToClient(x, y) {
      const rect = canvas.getBoundingClientRect();
      const [sx, sy] = toScreen([x, y]);
      return { x: rect.left + sx, y: rect.top + sy };
    },
  };
  window.gtdAnnotate.ready = start();
})();
