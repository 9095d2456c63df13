// Pure geometry of the page: image <-> screen transforms, hit tests, clamping. No DOM, no state:
// every input is an argument, so `node --test tests/annotate/js/` checks these functions alone.
// Image coordinates follow gtd.masks: (x, y) with pixel centres at integers; a view maps them
// to screen (CSS) pixels as screen = image * scale + offset.

export const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

export function toScreen(view, p) {
  return [p[0] * view.scale + view.ox, p[1] * view.scale + view.oy];
}

export function toImage(view, sx, sy) {
  return [(sx - view.ox) / view.scale, (sy - view.oy) / view.scale];
}

export function clampPoint(p, width, height) {
  // Inside the image, rounded to 1/100 pixel so the JSON stays readable.
  const x = Math.min(Math.max(p[0], 0), width - 1);
  const y = Math.min(Math.max(p[1], 0), height - 1);
  return [Math.round(x * 100) / 100, Math.round(y * 100) / 100];
}

export function segmentProjection(p, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / len2));
  const q = [a[0] + t * dx, a[1] + t * dy];
  return { point: q, distance: dist(p, q) };
}

export function pointInPolygon(p, pts) {
  let inside = false;
  for (let i = 0, j = pts.length - 1; i < pts.length; j = i++) {
    const [xi, yi] = pts[i];
    const [xj, yj] = pts[j];
    if (yi > p[1] !== yj > p[1] && p[0] < ((xj - xi) * (p[1] - yi)) / (yj - yi) + xi) inside = !inside;
  }
  return inside;
}

export function shapeContains(s, p, tolerance) {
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

// The vertex under p (image coordinates) within `tolerance` image pixels: the selected shape
// first, then the others from the top down. `visible(i)` says whether shape i is shown.
export function hitVertex(shapes, p, { tolerance, selected = -1, visible = () => true }) {
  const order = [];
  if (selected >= 0) order.push(selected);
  for (let i = shapes.length - 1; i >= 0; i--) if (i !== selected) order.push(i);
  for (const i of order) {
    if (!visible(i)) continue;
    const pts = shapes[i].points;
    for (let k = 0; k < pts.length; k++) if (dist(p, pts[k]) <= tolerance) return { shape: i, vertex: k };
  }
  return null;
}

// The nearest edge of shape `index` (a polygon or linestrip) within `tolerance` image pixels,
// with the insertion index and the projected point.
export function hitEdge(shapes, index, p, { tolerance }) {
  if (index < 0) return null;
  const s = shapes[index];
  const type = s.shape_type || "polygon";
  if (type !== "polygon" && type !== "linestrip") return null;
  const pts = s.points;
  const n = type === "polygon" ? pts.length : pts.length - 1;
  let best = null;
  for (let k = 0; k < n; k++) {
    const proj = segmentProjection(p, pts[k], pts[(k + 1) % pts.length]);
    if (proj.distance <= tolerance && (!best || proj.distance < best.distance)) {
      best = { shape: index, index: k + 1, point: proj.point, distance: proj.distance };
    }
  }
  return best;
}

// Indices of the visible shapes containing p, topmost first.
export function hitShapes(shapes, p, { tolerance, visible = () => true }) {
  const hits = [];
  for (let i = shapes.length - 1; i >= 0; i--) {
    if (visible(i) && shapeContains(shapes[i], p, tolerance)) hits.push(i);
  }
  return hits;
}

// (x, y, w, h) of the box spanned by two corners.
export function boxFromCorners(a, b) {
  return [Math.min(a[0], b[0]), Math.min(a[1], b[1]), Math.abs(b[0] - a[0]), Math.abs(b[1] - a[1])];
}

// A move (dx, dy) of the points, limited so that every point stays inside the image.
export function moveInside(points, dx, dy, width, height) {
  const xs = points.map((q) => q[0]);
  const ys = points.map((q) => q[1]);
  const mx = Math.min(Math.max(dx, -Math.min(...xs)), width - 1 - Math.max(...xs));
  const my = Math.min(Math.max(dy, -Math.min(...ys)), height - 1 - Math.max(...ys));
  return points.map((q) => clampPoint([q[0] + mx, q[1] + my], width, height));
}

// The view that fits a width x height image into a cw x ch canvas with a margin. The image
// spans [-0.5, W - 0.5] in image coordinates (pixel centres at integers).
export function fitView(cw, ch, width, height, margin = 20) {
  const scale = Math.max(0.01, Math.min((cw - 2 * margin) / width, (ch - 2 * margin) / height));
  return {
    scale,
    ox: (cw - width * scale) / 2 + 0.5 * scale,
    oy: (ch - height * scale) / 2 + 0.5 * scale,
  };
}

// The view zoomed by `factor` about a screen point (which stays where it is), scale in [0.05, 64].
export function zoomView(view, screen, factor) {
  const scale = Math.min(64, Math.max(0.05, view.scale * factor));
  const f = scale / view.scale;
  return { scale, ox: screen[0] - (screen[0] - view.ox) * f, oy: screen[1] - (screen[1] - view.oy) * f };
}
