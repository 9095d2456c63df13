// Edit tool: select (clicking again walks down through overlapping polygons), drag vertices,
// insert a vertex on an edge, Shift+click removes one, drag a polygon, relabel, duplicate, delete.

import { POLY_MIN_POINTS, changed, editable, mutate, snapshot, state } from "../document.js";
import { hitEdge, hitShapes, hitVertex, moveInside } from "../geometry.js";
import { renderPalette, renderShapeList } from "../panels.js";
import { $, canvas, clampPoint, requestRender, setStatus, visibleShape } from "../view.js";

const VERTEX_HIT_PX = 7; // screen pixels within which a vertex is hit
const EDGE_HIT_PX = 5; // screen pixels within which an edge is hit

export const shapesUnder = (p) =>
  hitShapes(state.shapes, p, { tolerance: EDGE_HIT_PX / state.view.scale, visible: visibleShape });

export function select(i) {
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

export function onDown(e, p, screen) {
  const vertex = hitVertex(state.shapes, p, {
    tolerance: VERTEX_HIT_PX / state.view.scale,
    selected: state.selected,
    visible: visibleShape,
  });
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
  const selected = state.selected >= 0 && visibleShape(state.selected) ? state.selected : -1;
  const edge = hitEdge(state.shapes, selected, p, { tolerance: EDGE_HIT_PX / state.view.scale });
  if (edge && !state.readOnly) {
    // Clicking an edge inserts a vertex there, ready to drag (one undo step).
    const before = snapshot();
    state.shapes[edge.shape].points.splice(edge.index, 0, clampPoint(edge.point));
    state.selectedVertex = edge.index;
    state.drag = { type: "vertex", before, moved: true };
    requestRender();
    return;
  }
  const hits = shapesUnder(p);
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

export function onMove(d, p) {
  if (d.type === "vertex") {
    state.shapes[state.selected].points[state.selectedVertex] = clampPoint(p);
    d.moved = true;
  } else if (d.type === "move" && !state.readOnly) {
    const dx = p[0] - d.start[0];
    const dy = p[1] - d.start[1];
    if (Math.hypot(dx, dy) * state.view.scale < 2 && !d.moved) return;
    // Keep the whole polygon inside the image.
    state.shapes[state.selected].points = moveInside(d.original, dx, dy, state.width, state.height);
    d.moved = true;
  }
}

export function onUp(d) {
  if ((d.type === "vertex" || d.type === "move") && d.moved) {
    state.history.record(d.before);
    changed();
  } else if (d.type === "move" && d.next >= 0) {
    select(d.next); // clicking again on overlapping polygons walks down through them
  }
}

export function deleteSelection() {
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

export function chooseType(index) {
  state.typeIndex = index;
  const i = state.selected;
  if (i >= 0 && state.shapes[i].label !== state.types[index].name) {
    mutate(() => (state.shapes[i].label = state.types[index].name));
  }
  renderPalette();
  requestRender();
}

export function duplicateSelected(typeIndex) {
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
