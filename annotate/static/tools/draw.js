// Draw tool: click to add vertices; Enter, a double-click or a click on the first point closes.

import { editable, mutate, newShape, state } from "../document.js";
import { dist } from "../geometry.js";
import { clampPoint, requestRender, setStatus, toScreen, typeColour } from "../view.js";

const VERTEX_HIT_PX = 7; // screen pixels within which the first point closes the polygon
const SAME_POINT_PX = 2; // a click this close to the last point adds nothing

export function onDown(e, p) {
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

export function closeDrawing() {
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

export function cancelDrawing() {
  if (state.drawing) {
    state.drawing = null;
    requestRender();
    return true;
  }
  return false;
}

export function overlay(g) {
  if (!state.drawing) return;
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
