import assert from "node:assert/strict";
import { test } from "node:test";

import { History } from "../../../annotate/static/history.js";

test("undo and redo walk the snapshots; a new change forgets the redo side", () => {
  const h = new History();
  h.record("a");
  h.record("b");
  assert.equal(h.undo("c"), "b");
  assert.equal(h.undo("b"), "a");
  assert.equal(h.undo("a"), null);
  assert.equal(h.redo("a"), "b");
  h.record("x");
  assert.equal(h.canRedo, false);
  assert.equal(h.redo("y"), null);
});

test("the history is bounded by count and by characters, keeping the newest", () => {
  const h = new History({ limit: 3, chars: 1e9 });
  for (const s of ["1", "2", "3", "4", "5"]) h.record(s);
  assert.deepEqual(h.undoStack, ["3", "4", "5"]);
  const small = new History({ limit: 100, chars: 10 });
  for (const s of ["aaaa", "bbbb", "cccc"]) small.record(s);
  assert.deepEqual(small.undoStack, ["bbbb", "cccc"]);
  const one = new History({ limit: 100, chars: 1 });
  one.record("a very long snapshot");
  assert.equal(one.canUndo, true); // the last step is always kept
});
