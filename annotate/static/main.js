// gtd-annotate page: polygon labelling of grasp types on a canvas, saved as labelme JSON.
// ES modules, no build step: api (the server), geometry (pure), history (undo), document (state,
// edits, saving), view (canvas), panels, one module per tool (tools/), and this entry point
// (modes, mouse and keys, opening images, depth view, pre-annotation, start).

import { api, idUrl, send } from "./api.js";
import { editable, flushSave, mutate, redo, saveNow, setReview, state, undo } from "./document.js";
import { toScreen as geometryToScreen } from "./geometry.js";
import { renderList, renderPalette, renderProposals, renderShapeList, renderViewButton } from "./panels.js";
import * as assistTool from "./tools/assist.js";
import * as brushTool from "./tools/brush.js";
import * as drawTool from "./tools/draw.js";
import * as editTool from "./tools/edit.js";
import {
  $,
  canvas,
  canvasCentre,
  clientToImage,
  fitView,
  render,
  requestRender,
  resizeCanvas,
  screenOf,
  setStatus,
  zoomAt,
} from "./view.js";

const VIEW_MODES = ["rgb", "depth", "blend"];
const TOOLS = { draw: drawTool, edit: editTool, assist: assistTool, brush: brushTool };

export function setMode(mode) {
  if (mode !== "assist") assistTool.end();
  state.mode = mode;
  if (mode !== "draw") drawTool.cancelDrawing();
  canvas.className = mode;
  for (const m of Object.keys(TOOLS)) $(`mode-${m}`).classList.toggle("active", mode === m);
  if (mode === "assist") {
    setStatus("drag a box around the object (then click to refine: Shift+click marks background, Alt+drag scribbles)");
  }
  if (mode === "brush") {
    setStatus(
      state.selected >= 0
        ? `brush ${state.brushRadius} px: drag to add to the selected polygon, Shift+drag to erase, [ ] resize`
        : "brush: select a polygon first (click it), then drag to add, Shift+drag to erase",
    );
  }
  requestRender();
}

// ---------------------------------------------------------------- mouse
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
  TOOLS[state.mode].onDown(e, p, screen);
}

// Which tool a drag belongs to, by its type.
const DRAG_TOOLS = { box: assistTool, scribble: assistTool, brush: brushTool, vertex: editTool, move: editTool };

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
  } else if (d && DRAG_TOOLS[d.type]) {
    DRAG_TOOLS[d.type].onMove(d, p);
  }
  requestRender();
}

function onMouseUp() {
  const d = state.drag;
  state.drag = null;
  canvas.classList.remove("panning");
  if (d && DRAG_TOOLS[d.type]) DRAG_TOOLS[d.type].onUp(d);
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
    else if (key === "d") editTool.duplicateSelected();
    else return;
    e.preventDefault();
    return;
  }
  if (e.altKey) return;
  const digit = /^Digit([1-9])$/.exec(e.code || "");
  if (e.shiftKey && digit && Number(digit[1]) <= state.types.length) {
    editTool.duplicateSelected(Number(digit[1]) - 1); // Shift+1-6: the selected region again, as that type
  } else if (/^[1-9]$/.test(key) && Number(key) <= state.types.length) {
    editTool.chooseType(Number(key) - 1);
  } else if (key === "n") setMode("draw");
  else if (key === "e") setMode("edit");
  else if (key === "b") setMode(state.mode === "brush" ? "edit" : "brush");
  else if (key === "[") brushTool.resize(0.8);
  else if (key === "]") brushTool.resize(1.25);
  else if (key === "v") cycleView();
  else if (key === "Enter") {
    if (state.assist) {
      assistTool.end();
      setMode("edit");
    } else drawTool.closeDrawing();
  } else if (key === "Escape") {
    if (assistTool.end()) setMode("edit");
    else if (!drawTool.cancelDrawing()) editTool.select(-1);
  } else if (key === "Delete" || key === "Backspace") editTool.deleteSelection();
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

// ---------------------------------------------------------------- pre-annotation
async function preannotate() {
  if (!state.config || !state.config.preannotate || !state.currentId || !editable()) return;
  const id = state.currentId;
  setStatus("predicting…");
  try {
    const r = await send("POST", idUrl("/api/preannotate/", id), "{}");
    if (state.currentId !== id) return;
    state.proposals = r.shapes;
    setStatus(`${r.shapes.length} proposals: accept, then edit, or discard`, "ok");
  } catch (err) {
    setStatus(`pre-annotation failed: ${err.message}`, "error");
  }
  renderProposals();
  requestRender();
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

export async function openImage(id) {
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
  // The server's size is the image as shown, EXIF orientation applied (as the browser draws it).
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
  state.history.clear();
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

// Images added to images/ while the page is open appear when the tab gets the focus again.
async function refreshImages() {
  if (!state.config) return;
  try {
    const images = (await api("/api/images")).images;
    const known = new Set(state.images.map((x) => x.id));
    const added = images.filter((x) => !known.has(x.id)).length;
    if (added) {
      state.images = images;
      renderList();
      setStatus(`${added} new image${added === 1 ? "" : "s"} in images/`, "ok");
    }
  } catch (_) {
    // the list is refreshed again on the next focus
  }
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
  window.addEventListener("focus", refreshImages);
  window.addEventListener("beforeunload", (e) => {
    if (state.dirty || state.saving) {
      saveNow();
      e.preventDefault();
      e.returnValue = "";
    }
  });
  $("filter-text").addEventListener("input", renderList);
  $("filter-status").addEventListener("change", renderList);
  for (const m of Object.keys(TOOLS)) $(`mode-${m}`).addEventListener("click", () => setMode(m));
  $("duplicate").addEventListener("click", () => editTool.duplicateSelected());
  $("view-mode").addEventListener("click", cycleView);
  $("review").addEventListener("change", () => setReview($("review").value));
  $("replace-file").addEventListener("click", replaceBrokenFile);
  $("undo").addEventListener("click", undo);
  $("redo").addEventListener("click", redo);
  $("delete").addEventListener("click", editTool.deleteSelection);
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
    $("assist-prior-label").hidden = !state.config.assist_types;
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
    const [sx, sy] = geometryToScreen(state.view, [x, y]);
    return { x: rect.left + sx, y: rect.top + sy };
  },
};
window.gtdAnnotate.ready = start();
