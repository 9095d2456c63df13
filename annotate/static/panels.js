// The side panels: the image list with progress, the grasp-type palette, the polygon list, the
// proposals bar and the view button.

import { state } from "./document.js";
import { openImage, setMode } from "./main.js";
import { chooseType, select } from "./tools/edit.js";
import { $, requestRender, typeColour, visibleShape } from "./view.js";

export function renderList() {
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

export function renderPalette() {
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

export function renderShapeList() {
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
  $("undo").disabled = !state.history.canUndo && !state.drawing;
  $("redo").disabled = !state.history.canRedo;
}

export function renderProposals() {
  const n = state.proposals.length;
  $("proposals").hidden = n === 0;
  $("proposal-count").textContent = `${n} proposed`;
}

export function renderViewButton() {
  const b = $("view-mode");
  b.textContent = { rgb: "RGB", depth: "Depth", blend: "Blend" }[state.viewMode];
  b.disabled = !state.hasDepth;
  b.title = state.hasDepth ? "RGB / depth / blend (V)" : "this image has no depth/ID.png";
}
