// The document being edited: one state object (the open image, its labelme document, the
// selection, the view), every change to the shapes (one undo step, then an autosave), and saving.

import { idUrl, send } from "./api.js";
import { History } from "./history.js";
import { renderList, renderShapeList } from "./panels.js";
import { $, requestRender, setStatus } from "./view.js";

export const AUTOSAVE_MS = 300; // delay after the last change before saving
export const REVIEW_STATES = ["todo", "labelled", "needs_review", "accepted"];
export const POLY_MIN_POINTS = { polygon: 3, linestrip: 2, points: 1 };

export const state = {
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
  history: new History({ limit: 300, chars: 40e6 }),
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
  assist: null, // {box, positive, negative, scribble, shape, type} while an assisted polygon is refined
  assistSeq: 0,
  assistPending: false,
  brushRadius: 6, // image pixels
  brushPending: 0, // brush strokes sent to the server and not yet answered
  shiftDown: false,
  replace: false, // the next save may replace a label file that does not open
};

export const snapshot = () => JSON.stringify(state.shapes);

export function editable() {
  if (state.readOnly) {
    setStatus("this image's labels could not be opened; nothing is saved (see the message above)", "error");
    return false;
  }
  return !!state.image;
}

export function changed() {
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

export function mutate(fn) {
  // Every change to the shapes goes through here: one undo step, then an autosave.
  if (!editable()) return;
  const before = snapshot();
  fn();
  state.history.record(before);
  changed();
}

export function newShape(label, points) {
  return { label, points, group_id: null, description: "", shape_type: "polygon", flags: {} };
}

export function undo() {
  if (state.drawing) {
    state.drawing.pop();
    if (state.drawing.length === 0) state.drawing = null;
    requestRender();
    return;
  }
  if (!state.history.canUndo || !editable()) return;
  state.shapes = JSON.parse(state.history.undo(snapshot()));
  state.selected = -1;
  state.selectedVertex = -1;
  changed();
}

export function redo() {
  if (!state.history.canRedo || !editable()) return;
  state.shapes = JSON.parse(state.history.redo(snapshot()));
  state.selected = -1;
  state.selectedVertex = -1;
  changed();
}

export function setReview(value) {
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

// ---------------------------------------------------------------- saving
function buildDoc() {
  return Object.assign({}, state.docBase, {
    shapes: state.shapes,
    imageHeight: state.height,
    imageWidth: state.width,
  });
}

export function scheduleSave() {
  if (state.readOnly) return;
  clearTimeout(state.saveTimer);
  state.saveTimer = setTimeout(() => saveNow(), AUTOSAVE_MS);
}

export function saveNow() {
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
      const r = await send("PUT", idUrl("/api/labels/", id) + (replace ? "?replace=1" : ""), body);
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

export async function flushSave() {
  if (state.saveTimer || (state.dirty && !state.saving && !state.lastError)) await saveNow();
  while (state.saving) await state.saving;
}
