// The canvas: image <-> screen coordinates for the current view, fitting and zooming, and
// rendering (the image and polygons on a cached layer, the selection and tool overlays on top).

import { state } from "./document.js";
import * as geometry from "./geometry.js";
import * as assistTool from "./tools/assist.js";
import * as brushTool from "./tools/brush.js";
import * as drawTool from "./tools/draw.js";

export const $ = (id) => document.getElementById(id);
export const canvas = $("canvas");
const ctx = canvas.getContext("2d");
const TAG_LIMIT = 150; // above this many visible polygons only the selected one has a name tag

export function setStatus(text, kind = "") {
  const el = $("status");
  el.textContent = text;
  el.className = kind;
}

export const toScreen = (p) => geometry.toScreen(state.view, p);

export function clientToImage(clientX, clientY) {
  const rect = canvas.getBoundingClientRect();
  return geometry.toImage(state.view, clientX - rect.left, clientY - rect.top);
}

export function screenOf(e) {
  const rect = canvas.getBoundingClientRect();
  return [e.clientX - rect.left, e.clientY - rect.top];
}

export const clampPoint = (p) => geometry.clampPoint(p, state.width, state.height);

export const visibleShape = (i) => !state.hidden.has(state.shapes[i].label);

export function resizeCanvas() {
  const dpr = window.devicePixelRatio || 1;
  canvas.width = Math.max(1, Math.round(canvas.clientWidth * dpr));
  canvas.height = Math.max(1, Math.round(canvas.clientHeight * dpr));
  requestRender();
}

export function fitView() {
  if (!state.image) return;
  state.view = geometry.fitView(canvas.clientWidth, canvas.clientHeight, state.width, state.height);
  requestRender();
}

export function zoomAt(screen, factor) {
  state.view = geometry.zoomView(state.view, screen, factor);
  requestRender();
}

export const canvasCentre = () => [canvas.clientWidth / 2, canvas.clientHeight / 2];

// ---------------------------------------------------------------- drawing
const layer = { canvas: document.createElement("canvas"), ctx: null, key: null };
layer.ctx = layer.canvas.getContext("2d");
let g = ctx; // the context the drawing functions paint on: the screen, or the cached layer
let renderQueued = false;

export function requestRender() {
  if (renderQueued) return;
  renderQueued = true;
  requestAnimationFrame(() => {
    renderQueued = false;
    render();
  });
}

export function typeColour(label, alpha) {
  const t = state.types.find((x) => x.name === label);
  const [r, gr, b] = t ? t.colour : [200, 200, 200];
  return `rgba(${r}, ${gr}, ${b}, ${alpha})`;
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
    g.arc(pts[0][0], pts[0][1], geometry.dist(pts[0], pts[1]), 0, 2 * Math.PI);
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

export function drawBox(gc, a, b) {
  if (!a || !b) return;
  const [x0, y0] = toScreen(a);
  const [x1, y1] = toScreen(b);
  gc.setLineDash([5, 4]);
  gc.lineWidth = 1.5;
  gc.strokeStyle = "#fff";
  gc.strokeRect(Math.min(x0, x1), Math.min(y0, y1), Math.abs(x1 - x0), Math.abs(y1 - y0));
  gc.setLineDash([]);
}

export function render() {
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
  state.tagsTaken = [];
  if (visible.length <= TAG_LIMIT) visible.forEach((s) => drawTag(s, state.tagsTaken));
}

function drawOverlays() {
  if (state.selected >= 0 && state.selected < state.shapes.length && visibleShape(state.selected)) {
    const s = state.shapes[state.selected];
    drawShape(s, { selected: true });
    drawTag(s, state.tagsTaken.slice());
    drawVertices(s, state.selectedVertex);
  }
  drawTool.overlay(g);
  assistTool.overlay(g);
  if (state.mode === "brush") brushTool.overlay(g);
}
