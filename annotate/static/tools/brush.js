// Brush tool: drag on the selected polygon to add to it, Shift+drag to erase; the server traces
// the result back into polygons ([ and ] resize the brush).

import { idUrl, send } from "../api.js";
import { editable, mutate, state } from "../document.js";
import { dist } from "../geometry.js";
import { select, shapesUnder } from "./edit.js";
import { clampPoint, requestRender, setStatus, toScreen, typeColour } from "../view.js";

export function onDown(e, p) {
  if (!editable()) return;
  const i = state.selected;
  if (i < 0) {
    setStatus("brush: select a polygon first (click it), then drag", "error");
    const hits = shapesUnder(p);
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

export function onMove(d, p) {
  const q = clampPoint(p);
  if (dist(q, d.path[d.path.length - 1]) >= Math.max(0.5, state.brushRadius / 3)) d.path.push(q);
}

export async function onUp(d) {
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
    const r = await send("POST", idUrl("/api/brush/", id), body);
    const i = state.shapes.indexOf(s);
    if (state.currentId !== id || i < 0) return;
    const pieces = r.polygons.map((points) =>
      Object.assign(JSON.parse(JSON.stringify(s)), { points, shape_type: "polygon" }),
    );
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

export function resize(factor) {
  state.brushRadius = Math.min(200, Math.max(1, Math.round(state.brushRadius * factor * 2) / 2));
  setStatus(`brush radius ${state.brushRadius} px`);
  requestRender();
}

export function overlay(g) {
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
