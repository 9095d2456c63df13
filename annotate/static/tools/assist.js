// Assist tool: drag a box around an object -> a polygon from the server (GrabCut, or a grasp
// type's map with a model). Then click the object to add it, Shift+click background, Alt+drag to
// scribble on the object (Alt+Shift+drag: on the background); every refinement asks again.

import { idUrl, send } from "../api.js";
import { editable, mutate, newShape, state } from "../document.js";
import { boxFromCorners, dist } from "../geometry.js";
import { select } from "./edit.js";
import { $, clampPoint, drawBox, requestRender, setStatus, toScreen } from "../view.js";

const DRAG_PX = 4; // a press that moves less than this is a click
const SCRIBBLE_RADIUS = 3; // image pixels

const usesModel = () => !!(state.config && state.config.assist_types && $("assist-model").checked);
const usesPrior = () => usesModel() && $("assist-prior").checked;

function start(box) {
  state.assist = {
    box,
    positive: [],
    negative: [],
    scribble: [],
    shape: null,
    label: state.types[state.typeIndex].name,
    type: usesModel() ? state.types[state.typeIndex].name : null,
    prior: usesPrior() ? "probs" : null,
  };
  request();
}

export function end() {
  if (!state.assist) return false;
  state.assist = null;
  requestRender();
  return true;
}

async function request() {
  const a = state.assist;
  if (!a || !state.currentId) return;
  const id = state.currentId;
  const seq = ++state.assistSeq;
  const body = { box: a.box, positive: a.positive, negative: a.negative };
  if (a.type) body.type = a.type;
  if (a.prior) body.prior = a.prior;
  if (a.scribble.length) body.scribble = a.scribble;
  setStatus(a.type ? `finding ${a.type} in the box…` : "finding the object in the box…");
  state.assistPending = true;
  try {
    const r = await send("POST", idUrl("/api/assist/", id), body);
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

export function onDown(e, p) {
  if (!editable()) return;
  if (e.altKey && state.assist) {
    state.drag = { type: "scribble", erase: e.shiftKey, path: [clampPoint(p)] };
    return;
  }
  state.drag = { type: "box", start: clampPoint(p), end: clampPoint(p), shift: e.shiftKey };
}

export function onMove(d, p) {
  if (d.type === "box") d.end = clampPoint(p);
  else if (d.type === "scribble") {
    const q = clampPoint(p);
    if (dist(q, d.path[d.path.length - 1]) >= 1) d.path.push(q);
  }
}

export function onUp(d) {
  if (d.type === "scribble") {
    state.assist.scribble.push({ radius: SCRIBBLE_RADIUS, erase: d.erase, path: d.path });
    request();
    requestRender();
    return;
  }
  const moved = dist(d.start, d.end) * state.view.scale >= DRAG_PX;
  if (moved) {
    start(boxFromCorners(d.start, d.end));
  } else if (state.assist) {
    (d.shift ? state.assist.negative : state.assist.positive).push(d.start);
    request();
  } else {
    setStatus("drag a box around the object", "error");
  }
  requestRender();
}

export function overlay(g) {
  const d = state.drag;
  if (d && d.type === "box") drawBox(g, d.start, d.end);
  const a = state.assist;
  if (!a) return;
  const [x, y, w, h] = a.box;
  drawBox(g, [x, y], [x + w, y + h]);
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
  const strokes = [...a.scribble, ...(d && d.type === "scribble" ? [d] : [])];
  for (const s of strokes) {
    g.beginPath();
    s.path.map(toScreen).forEach((q, k) => (k === 0 ? g.moveTo(q[0], q[1]) : g.lineTo(q[0], q[1])));
    g.lineWidth = Math.max(2, 2 * SCRIBBLE_RADIUS * state.view.scale);
    g.lineCap = "round";
    g.strokeStyle = s.erase ? "rgba(255, 77, 77, 0.6)" : "rgba(61, 220, 132, 0.6)";
    g.stroke();
  }
}
