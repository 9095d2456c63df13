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
    ctx.beginPath();
    if (type === "rectangle" || type === "mask") {
      const [a, b] = pts;
      ctx.rect(Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1]));
      return true;
    }
    if (type === "circle") {
      ctx.arc(pts[0][0], pts[0][1], dist(pts[0], pts[1]), 0, 2 * Math.PI);
      return true;
    }
    if (type === "point" || type === "points") {
      for (const p of pts) {
        ctx.moveTo(p[0] + 5, p[1]);
        ctx.arc(p[0], p[1], 5, 0, 2 * Math.PI);
      }
      return true;
    }
    pts.forEach((p, k) => (k === 0 ? ctx.moveTo(p[0], p[1]) : ctx.lineTo(p[0], p[1])));
    if (type === "polygon") {
      ctx.closePath();
      return true;
    }
    return false; // line, linestrip: stroke only
  }

  function drawShape(s, { selected = false, proposal = false } = {}) {
    const filled = tracePath(s);
    if (filled) {
      ctx.fillStyle = typeColour(s.label, selected ? 0.5 : proposal ? 0.18 : 0.32);
      ctx.fill();
    }
    ctx.setLineDash(proposal ? [6, 4] : []);
    ctx.lineWidth = selected ? 3 : 2;
    ctx.strokeStyle = typeColour(s.label, 1);
    ctx.stroke();
    if (selected) {
      ctx.lineWidth = 1;
      ctx.strokeStyle = "rgba(255, 255, 255, 0.9)";
      ctx.stroke();
    }
    ctx.setLineDash([]);
  }

  function drawVertices(s, selectedVertex) {
    s.points.forEach((p, k) => {
      const [x, y] = toScreen(p);
      ctx.fillStyle = k === selectedVertex ? "#ffffff" : typeColour(s.label, 1);
      ctx.strokeStyle = "#000";
      ctx.lineWidth = 1;
      ctx.fillRect(x - 4, y - 4, 8, 8);
      ctx.strokeRect(x - 4, y - 4, 8, 8);
    });
  }

  function drawTag(s, taken) {
    // A name tag above the polygon's top vertex, moved down while it would cover another tag.
    let top = s.points[0];
    for (const p of s.points) if (p[1] < top[1]) top = p;
    const [x, y0] = toScreen(top);
    ctx.font = "12px system-ui, sans-serif";
    const w = ctx.measureText(s.label).width + 8;
    const overlaps = (y) => taken.some((r) => Math.abs(r.x - x) < (r.w + w) / 2 && Math.abs(r.y - y) < 16);
    let y = y0 - 20;
    for (let k = 0; k < 6 && overlaps(y); k++) y += 17;
    taken.push({ x, y, w });
    ctx.fillStyle = typeColour(s.label, 0.85);
    ctx.fillRect(x - w / 2, y, w, 16);
    ctx.fillStyle = "#fff";
    ctx.textAlign = "center";
    ctx.textBaseline = "middle";
    ctx.fillText(s.label, x, y + 8);
  }

  function render() {
    const dpr = window.devicePixelRatio || 1;
    ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
    ctx.clearRect(0, 0, canvas.width, canvas.height);
    if (!state.image) return;
    const v = state.view;
    ctx.imageSmoothingEnabled = v.scale < 3;
    ctx.drawImage(state.image, v.ox - 0.5 * v.scale, v.oy - 0.5 * v.scale, state.width * v.scale, state.height * v.scale);
    state.shapes.forEach((s, i) => {
      if (visibleShape(i)) drawShape(s, { selected: i === state.selected });
    });
    state.proposals.forEach((s) => {
      if (!state.hidden.has(s.label)) drawShape(s, { proposal: true });
    });
    const taken = [];
    state.shapes.forEach((s, i) => {
      if (visibleShape(i)) drawTag(s, taken);
    });
    if (state.selected >= 0 && visibleShape(state.selected)) {
      drawVertices(state.shapes[state.selected], state.selectedVertex);
    }
    if (state.drawing) drawInProgress();
  }

  function drawInProgress() {
    const label = state.types[state.typeIndex].name;
    const pts = state.drawing.map(toScreen);
    ctx.beginPath();
    pts.forEach((p, k) => (k === 0 ? ctx.moveTo(p[0], p[1]) : ctx.lineTo(p[0], p[1])));
    if (state.mouse) {
      const m = toScreen(clampPoint(state.mouse));
      ctx.lineTo(m[0], m[1]);
    }
    ctx.lineWidth = 2;
    ctx.strokeStyle = typeColour(label, 1);
    ctx.stroke();
    pts.forEach((p, k) => {
      const closing = k === 0 && pts.length >= 3 && state.mouse && dist(toScreen(state.mouse), p) <= VERTEX_HIT_PX;
      ctx.fillStyle = closing ? "#fff" : typeColour(label, 1);
      const r = k === 0 ? 5 : 3;
      ctx.fillRect(p[0] - r, p[1] - r, 2 * r, 2 * r);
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
    if (state.undo.length > HISTORY_LIMIT) state.undo.shift();
    state.redo = [];
  }

  function changed() {
    state.dirty = true;
    state.changes += 1;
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
    renderShapeList();
    requestRender();
  }

  function setMode(mode) {
    state.mode = mode;
    if (mode === "edit") cancelDrawing();
    canvas.className = mode;
    $("mode-draw").classList.toggle("active", mode === "draw");
    $("mode-edit").classList.toggle("active", mode === "edit");
    requestRender();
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
    if (state.mode === "draw") {
      onDrawClick(e, p);
    } else {
      onEditDown(e, p, screen);
    }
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
    if (d && d.type === "pan") {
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
    if ((d.type === "vertex" || d.type === "move") && d.moved) {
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
    if (tag === "INPUT" || tag === "SELECT" || tag === "TEXTAREA") {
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
    if (ctrl) {
      if (key === "z" && e.shiftKey) redo();
      else if (key === "z") undo();
      else if (key === "y") redo();
      else if (key === "s") saveNow();
      else return;
      e.preventDefault();
      return;
    }
    if (e.altKey) return;
    if (/^[1-9]$/.test(key) && Number(key) <= state.types.length) {
      chooseType(Number(key) - 1);
    } else if (key === "n") setMode("draw");
    else if (key === "e") setMode("edit");
    else if (key === "Enter") closeDrawing();
    else if (key === "Escape") {
      if (!cancelDrawing()) select(-1);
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
    state.saving = (async () => {
      setStatus("saving…");
      try {
        const r = await api(idUrl("/api/labels/", id), {
          method: "PUT",
          headers: { "Content-Type": "application/json" },
          body,
        });
        if (state.currentId === id && state.changes === changesAtSend) state.dirty = false;
        const entry = state.images.find((x) => x.id === id);
        if (entry && !entry.labelled) {
          entry.labelled = true;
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
    state.docBase = data ? Object.assign({}, data.doc, { shapes: undefined }) : null;
    if (state.docBase) delete state.docBase.shapes;
    state.shapes = data ? data.doc.shapes : [];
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
    const labelled = state.images.filter((x) => x.labelled).length;
    $("progress-text").textContent = `${labelled} / ${state.images.length} labelled`;
    $("progress-bar").max = Math.max(1, state.images.length);
    $("progress-bar").value = labelled;
    state.visibleIds = [];
    for (const entry of state.images) {
      if (text && !entry.id.toLowerCase().includes(text)) continue;
      if (status === "labelled" && !entry.labelled) continue;
      if (status === "unlabelled" && entry.labelled) continue;
      state.visibleIds.push(entry.id);
      const li = document.createElement("li");
      li.dataset.id = entry.id;
      li.title = entry.file;
      li.classList.toggle("labelled", entry.labelled);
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
