// The state of a page: kept whole in the URL's query (so that an exact example can be shared),
// with undo/redo over committed changes.  A page calls `commit(state)` after a change it wants
// undoable (the end of a drag, an edited field) and `replace(state)` for transient ones.
'use strict';
class PageState {
  constructor(defaults, onChange) {
    this.defaults = defaults;
    this.onChange = onChange;
    this.undoStack = [];
    this.redoStack = [];
    const q = new URLSearchParams(location.search);
    this.state = { ...defaults };
    for (const k of Object.keys(defaults)) if (q.has(k)) this.state[k] = typeof defaults[k] === 'number' ? Number(q.get(k)) : q.get(k);
    this.committed = { ...this.state };
  }
  get() { return this.state; }
  writeUrl() {
    const q = new URLSearchParams();
    for (const [k, v] of Object.entries(this.state)) q.set(k, String(v));
    history.replaceState(null, '', '?' + q.toString());
  }
  replace(patch) {
    this.state = { ...this.state, ...patch };
    this.writeUrl();
    this.onChange(this.state);
  }
  commit(patch = {}) {
    this.state = { ...this.state, ...patch };
    if (JSON.stringify(this.state) !== JSON.stringify(this.committed)) {
      this.undoStack.push(this.committed);
      this.redoStack = [];
      this.committed = { ...this.state };
    }
    this.writeUrl();
    this.onChange(this.state);
  }
  undo() {
    if (!this.undoStack.length) return;
    this.redoStack.push(this.committed);
    this.committed = this.undoStack.pop();
    this.state = { ...this.committed };
    this.writeUrl();
    this.onChange(this.state);
  }
  redo() {
    if (!this.redoStack.length) return;
    this.undoStack.push(this.committed);
    this.committed = this.redoStack.pop();
    this.state = { ...this.committed };
    this.writeUrl();
    this.onChange(this.state);
  }
}
