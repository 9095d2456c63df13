// Undo and redo of the shapes as JSON snapshots, bounded by a count and by the characters kept.
// No DOM: tested with `node --test`.

export class History {
  constructor({ limit = 300, chars = 40e6 } = {}) {
    this.limit = limit;
    this.chars = chars; // 1,000 polygons are ~0.3 MB a snapshot
    this.undoStack = [];
    this.redoStack = [];
  }

  get canUndo() {
    return this.undoStack.length > 0;
  }

  get canRedo() {
    return this.redoStack.length > 0;
  }

  clear() {
    this.undoStack = [];
    this.redoStack = [];
  }

  // The snapshot from before a change; a new change forgets what could be redone.
  record(before) {
    this.undoStack.push(before);
    let chars = this.undoStack.reduce((n, x) => n + x.length, 0);
    while (this.undoStack.length > 1 && (this.undoStack.length > this.limit || chars > this.chars)) {
      chars -= this.undoStack.shift().length;
    }
    this.redoStack = [];
  }

  // The snapshot to go back to (`current` becomes redoable), or null.
  undo(current) {
    if (!this.undoStack.length) return null;
    this.redoStack.push(current);
    return this.undoStack.pop();
  }

  redo(current) {
    if (!this.redoStack.length) return null;
    this.undoStack.push(current);
    return this.redoStack.pop();
  }
}
