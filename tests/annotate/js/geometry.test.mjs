// node --test tests/annotate/js/: the page's pure geometry and undo history, without a browser.
import assert from "node:assert/strict";
import { test } from "node:test";

import * as g from "../../../annotate/static/geometry.js";

const square = { label: "power", shape_type: "polygon", points: [[10, 10], [20, 10], [20, 20], [10, 20]] };

test("screen and image coordinates invert each other", () => {
  const view = { scale: 4, ox: 12, oy: -3 };
  const s = g.toScreen(view, [2.5, 7]);
  assert.deepEqual(s, [22, 25]);
  assert.deepEqual(g.toImage(view, ...s), [2.5, 7]);
});

test("points are clamped into the image and rounded to 1/100 pixel", () => {
  assert.deepEqual(g.clampPoint([-3, 100.123456], 80, 60), [0, 59]);
  assert.deepEqual(g.clampPoint([12.34567, 8.001], 80, 60), [12.35, 8]);
});

test("point in polygon and shape containment", () => {
  assert.equal(g.pointInPolygon([15, 15], square.points), true);
  assert.equal(g.pointInPolygon([25, 15], square.points), false);
  assert.equal(g.shapeContains({ shape_type: "rectangle", points: [[20, 20], [10, 10]] }, [12, 18], 0), true);
  assert.equal(g.shapeContains({ shape_type: "circle", points: [[0, 0], [3, 4]] }, [4.9, 0], 0), true);
  assert.equal(g.shapeContains({ shape_type: "linestrip", points: [[0, 0], [10, 0]] }, [5, 4], 1), true);
  assert.equal(g.shapeContains({ shape_type: "point", points: [[0, 0]] }, [6, 0], 1), false);
});

test("segment projection clamps to the segment", () => {
  assert.deepEqual(g.segmentProjection([5, 3], [0, 0], [10, 0]), { point: [5, 0], distance: 3 });
  assert.deepEqual(g.segmentProjection([-4, 3], [0, 0], [10, 0]).point, [0, 0]);
  assert.equal(g.segmentProjection([1, 1], [2, 2], [2, 2]).distance, Math.SQRT2);
});

test("hit tests prefer the selected shape and skip hidden ones", () => {
  const other = { ...square, points: square.points.map(([x, y]) => [x + 0.5, y]) };
  const shapes = [square, other];
  assert.deepEqual(g.hitVertex(shapes, [10.2, 10], { tolerance: 1 }), { shape: 1, vertex: 0 });
  assert.deepEqual(g.hitVertex(shapes, [10.2, 10], { tolerance: 1, selected: 0 }), { shape: 0, vertex: 0 });
  assert.equal(g.hitVertex(shapes, [10.2, 10], { tolerance: 1, visible: () => false }), null);
  assert.deepEqual(g.hitShapes(shapes, [15, 15], { tolerance: 1 }), [1, 0]);
  const edge = g.hitEdge(shapes, 0, [15, 10.5], { tolerance: 1 });
  assert.deepEqual([edge.index, edge.point], [1, [15, 10]]);
  assert.equal(g.hitEdge(shapes, 0, [15, 13], { tolerance: 1 }), null);
  assert.equal(g.hitEdge(shapes, -1, [15, 10], { tolerance: 1 }), null);
});

test("a move keeps every point inside the image", () => {
  const moved = g.moveInside(square.points, 100, -100, 30, 25);
  assert.deepEqual(moved, [[19, 0], [29, 0], [29, 10], [19, 10]]);
});

test("boxes, fitting and zooming", () => {
  assert.deepEqual(g.boxFromCorners([30, 5], [10, 25]), [10, 5, 20, 20]);
  const view = g.fitView(840, 640, 80, 60, 20);
  assert.equal(view.scale, 10);
  // The image spans [-0.5, 79.5]: its left edge lands on the margin.
  assert.equal(g.toScreen(view, [-0.5, 0])[0], 20);
  const zoomed = g.zoomView(view, [100, 100], 2);
  assert.equal(zoomed.scale, 20);
  assert.deepEqual(g.toImage(zoomed, 100, 100), g.toImage(view, 100, 100));
  assert.equal(g.zoomView(view, [0, 0], 1e9).scale, 64);
});
