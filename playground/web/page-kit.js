// What every page shares: the state kept whole in the URL with undo/redo, the CLI runs (the
// latest request wins while a drag outruns the worker), the JSON with the CLI's own digits, the
// step controls and their keys, dragging handles with mouse, pen or touch (pointer events), the
// integer lattice, the trace table, and PNGs written by a command.  Nothing here computes what a
// page teaches: every value shown comes from softgfx.run.
'use strict';
(function () {
  const $ = (id) => document.getElementById(id);

  // ---- state -----------------------------------------------------------------------------------
  // `commit(patch)` after a change that should be undoable (the end of a drag, an edited field),
  // `replace(patch)` for transient ones (every move of a drag, the current step).
  class PageState {
    constructor(defaults, onChange) {
      this.defaults = defaults;
      this.onChange = onChange;
      this.undoStack = [];
      this.redoStack = [];
      const q = new URLSearchParams(location.search);
      this.state = { ...defaults };
      for (const k of Object.keys(defaults)) {
        if (q.has(k)) this.state[k] = typeof defaults[k] === 'number' ? Number(q.get(k)) : q.get(k);
      }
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
    undo() { this.travel(this.undoStack, this.redoStack); }
    redo() { this.travel(this.redoStack, this.undoStack); }
    travel(from, to) {
      if (!from.length) return;
      to.push(this.committed);
      this.committed = from.pop();
      this.state = { ...this.committed };
      this.writeUrl();
      this.onChange(this.state);
    }
  }

  // ---- running the CLI -------------------------------------------------------------------------
  // One command in flight per lane; a request made while one runs replaces any waiting one, so a
  // drag shows the latest coordinates.  body[data-busy] is set while any lane works (the browser
  // tests wait for it to clear).  A job is a function of softgfx (several runs, file reads) or an
  // argument list; its result is {args, json} (stdout parsed), {args, value}, or {args, error}.
  const lanes = new Set();
  function markBusy() {
    document.body.dataset.busy = [...lanes].some((l) => l.busy || l.next) ? '1' : '';
  }
  class Lane {
    constructor(onResult) { this.onResult = onResult; this.busy = false; this.next = null; lanes.add(this); }
    // Ends the running command (softgfx.cancel restarts the worker) and drops the waiting one.
    cancel() {
      this.next = null;
      markBusy();
      return softgfx.cancel();
    }
    request(job) {
      this.next = job;
      markBusy();
      if (!this.busy) this.pump();
    }
    async pump() {
      if (!this.next) return;
      const job = this.next;
      this.next = null;
      this.busy = true;
      markBusy();
      let result;
      try {
        if (typeof job === 'function') {
          result = { value: await job(softgfx) };
        } else {
          const r = await softgfx.run(job);
          result = r.code === 0 ? { args: job, json: parseKeepingNumbers(r.stdout) } : { args: job, error: r.stderr.trim() };
        }
      } catch (x) {
        result = { args: job, error: x.message };
      }
      this.busy = false;
      if (this.next) this.pump();
      markBusy();
      this.onResult(result);
    }
  }
  // One command's JSON or its error message (for jobs that run several commands).
  async function runJson(args) {
    const r = await softgfx.run(args);
    if (r.code !== 0) throw new Error(r.stderr.trim());
    return parseKeepingNumbers(r.stdout);
  }

  // JSON with each number's text as the CLI printed it (where the browser gives the source text),
  // so that tables show the library's own digits.
  class CliNumber {
    constructor(v, text) { this.v = v; this.text = text; }
    valueOf() { return this.v; }
    toString() { return this.text; }
    toJSON() { return this.v; }
  }
  function parseKeepingNumbers(text) {
    return JSON.parse(text, (k, v, context) =>
      typeof v === 'number' && k !== '' && context && context.source ? new CliNumber(v, context.source) : v);
  }
  // A command line as the user would type it.
  const commandLine = (args) => 'softgfx ' + args.map((a) => (/[\s"]/.test(a) || a === '' ? '"' + a + '"' : a)).join(' ');

  // ---- stepping --------------------------------------------------------------------------------
  // The buttons #first #back #play #forward #last, the #scrub range and #stepLabel, and the keys
  // ← → Home End Space; `length()` is the number of steps, the step is state.step (0 = none yet).
  function stepper(page, length, { interval = 400, key = 'step' } = {}) {
    let playing = null;
    const set = (k) => page.replace({ [key]: Math.max(0, Math.min(length(), k)) });
    const step = () => Number(page.get()[key]) || 0;
    function toggle() {
      if (playing) { clearInterval(playing); playing = null; $('play').textContent = 'Play'; return; }
      if (step() >= length()) set(0);
      $('play').textContent = 'Pause';
      playing = setInterval(() => (step() >= length() ? toggle() : set(step() + 1)), interval);
    }
    const wire = (id, f) => { if ($(id)) $(id).onclick = f; };
    wire('first', () => set(0));
    wire('last', () => set(length()));
    wire('back', () => set(step() - 1));
    wire('forward', () => set(step() + 1));
    wire('play', toggle);
    if ($('scrub')) $('scrub').oninput = (e) => set(Number(e.target.value));
    return {
      set, toggle, step,
      get playing() { return playing !== null; },
      // Shows the step on the scrub bar; returns the step clamped to the current length.
      show() {
        const n = length(), k = Math.min(step(), n);
        if ($('scrub')) { $('scrub').max = n; $('scrub').value = k; }
        if ($('stepLabel')) $('stepLabel').textContent = 'step ' + k + ' of ' + n;
        return k;
      },
    };
  }

  // Undo/redo (Ctrl+Z, Ctrl+Shift+Z, Ctrl+Y and the #undo #redo buttons), the stepper's keys and
  // any page keys ({key: handler}).  Keys typed into a text field stay there.
  function keyboard(page, steps, extra = {}) {
    if ($('undo')) $('undo').onclick = () => page.undo();
    if ($('redo')) $('redo').onclick = () => page.redo();
    document.addEventListener('keydown', (e) => {
      const t = e.target;
      if ((t.tagName === 'INPUT' && t.type !== 'range' && t.type !== 'checkbox') || t.tagName === 'TEXTAREA') return;
      const ctrl = e.ctrlKey || e.metaKey;
      if (ctrl && e.key.toLowerCase() === 'z') { e.preventDefault(); if (e.shiftKey) page.redo(); else page.undo(); return; }
      if (ctrl && e.key.toLowerCase() === 'y') { e.preventDefault(); page.redo(); return; }
      if (ctrl || t.tagName === 'SELECT') return;  // a list keeps its own arrow keys
      if (extra[e.key]) { e.preventDefault(); extra[e.key](e); return; }
      if (!steps) return;
      if (e.key === 'ArrowRight') { e.preventDefault(); steps.set(steps.step() + 1); }
      else if (e.key === 'ArrowLeft') { e.preventDefault(); steps.set(steps.step() - 1); }
      else if (e.key === 'Home') steps.set(0);
      else if (e.key === 'End') steps.set(1e9);
      else if (e.key === ' ') { e.preventDefault(); steps.toggle(); }
    });
  }

  // ---- the lattice -----------------------------------------------------------------------------
  // A view maps lattice (world) coordinates, y up, to canvas pixels: c pixels per unit, (ox, oy)
  // the canvas position of the origin; `down` views are image coordinates (row 0 at the top).
  const view = (c, ox, oy, down = false) => ({ c, ox, oy, down });
  const toScreen = (v, x, y) => [v.ox + x * v.c, v.down ? v.oy + y * v.c : v.oy - y * v.c];
  const toWorld = (v, px, py) => [(px - v.ox) / v.c, v.down ? (py - v.oy) / v.c : (v.oy - py) / v.c];
  const toLattice = (v, px, py) => toWorld(v, px, py).map(Math.round);

  // The grid (lines between lattice points when `cells`, else through them) and the axes.
  function drawGrid(g, v, { cells = false, color = '#e6e6e6' } = {}) {
    const { width, height } = g.canvas;
    g.fillStyle = '#fff';
    g.fillRect(0, 0, width, height);
    const off = cells ? 0.5 : 0;
    const x0 = Math.floor(-v.ox / v.c) - 1, x1 = Math.ceil((width - v.ox) / v.c) + 1;
    const y0 = Math.floor((v.oy - height) / v.c) - 1, y1 = Math.ceil(v.oy / v.c) + 1;
    const stride = v.c < 8 ? Math.ceil(8 / v.c) : 1;
    g.strokeStyle = color;
    g.lineWidth = 1;
    g.beginPath();
    for (let x = x0 - (x0 % stride); x <= x1; x += stride) { const [sx] = toScreen(v, x - off, 0); g.moveTo(sx, 0); g.lineTo(sx, height); }
    for (let y = y0 - (y0 % stride); y <= y1; y += stride) { const [, sy] = toScreen(v, 0, y - off); g.moveTo(0, sy); g.lineTo(width, sy); }
    g.stroke();
    g.strokeStyle = '#999';
    const [ax, ay] = toScreen(v, 0, 0);
    g.beginPath(); g.moveTo(ax, 0); g.lineTo(ax, height); g.moveTo(0, ay); g.lineTo(width, ay); g.stroke();
  }
  // A lattice point drawn as a pixel (a filled cell).
  function fillCell(g, v, x, y, color, inset = 1) {
    const [sx, sy] = toScreen(v, x - 0.5, y + 0.5);
    g.fillStyle = color;
    g.fillRect(sx + inset, sy + inset, v.c - 2 * inset, v.c - 2 * inset);
  }
  function path(g, v, pts, close) {
    g.beginPath();
    pts.forEach((p, i) => (i ? g.lineTo(...toScreen(v, p[0], p[1])) : g.moveTo(...toScreen(v, p[0], p[1]))));
    if (close) g.closePath();
  }
  function dot(g, v, p, color, r = 5) {
    g.fillStyle = color;
    g.beginPath();
    g.arc(...toScreen(v, p[0], p[1]), r, 0, 2 * Math.PI);
    g.fill();
  }
  function label(g, v, p, text, color = '#222', dx = 7, dy = -7) {
    const [sx, sy] = toScreen(v, p[0], p[1]);
    g.fillStyle = color;
    g.font = '12px system-ui, sans-serif';
    g.fillText(text, sx + dx, sy + dy);
  }

  // ---- dragging --------------------------------------------------------------------------------
  // Handles on a canvas: `handles()` lists {x, y, ...} in world coordinates; a press within reach
  // of one starts a drag, `move(handle, x, y)` gets the pointer's world position (rounded to the
  // lattice when `snap`) and `end()` is called when it is released.  With `add(x, y)` a press
  // away from every handle (without a drag) adds a point.  Mouse, pen and touch alike: the canvas
  // has touch-action: none.
  function canvasPosition(canvas, e) {
    const r = canvas.getBoundingClientRect();
    return [(e.clientX - r.left) * canvas.width / r.width, (e.clientY - r.top) * canvas.height / r.height];
  }
  function draggable(canvas, { view: getView, handles, move, end, add, snap = true, reach = 14 }) {
    let drag = null;
    const world = (v, e) => {
      const p = toWorld(v, ...canvasPosition(canvas, e));
      return snap ? p.map(Math.round) : p;
    };
    canvas.addEventListener('pointerdown', (e) => {
      const v = getView(canvas);
      const [px, py] = canvasPosition(canvas, e);
      let best = null;
      for (const h of handles()) {
        const [hx, hy] = toScreen(v, h.x, h.y);
        const d = Math.hypot(hx - px, hy - py);
        if (d < Math.max(reach, v.c * 0.7 * (snap ? 1 : 0)) && (!best || d < best.d)) best = { h, d };
      }
      e.preventDefault();
      if (!best) { if (add) add(...world(v, e)); return; }
      drag = { h: best.h, v };
      canvas.setPointerCapture(e.pointerId);
    });
    canvas.addEventListener('pointermove', (e) => { if (drag) move(drag.h, ...world(drag.v, e)); });
    // The release point counts too (moves may be coalesced before it).
    const stop = (e) => {
      if (!drag) return;
      if (e.type === 'pointerup') move(drag.h, ...world(drag.v, e));
      drag = null;
      if (end) end();
    };
    canvas.addEventListener('pointerup', stop);
    canvas.addEventListener('pointercancel', stop);
    return { get dragging() { return drag !== null; }, get view() { return drag ? drag.v : null; } };
  }

  // ---- tables and pictures ---------------------------------------------------------------------
  function cell(v) {
    if (v === null || v === undefined) return '';
    if (Array.isArray(v)) return '(' + v.map(cell).join(', ') + ')';
    if (typeof v === 'object' && !(v instanceof CliNumber)) return JSON.stringify(v);
    return String(v);
  }
  // The rows of a trace as a table in `container`, row `step` (1-based) highlighted; clicking a
  // row calls onPick(step).  `columns` fixes the first columns' order; `nulls` shows a null cell.
  function traceTable(container, rows, step, { columns = [], onPick, nulls = '', number = true } = {}) {
    const cols = [];
    for (const r of rows) for (const k of Object.keys(r)) if (!cols.includes(k)) cols.push(k);
    const rank = (c) => (columns.includes(c) ? columns.indexOf(c) : columns.length);
    cols.sort((p, q) => rank(p) - rank(q));
    const t = document.createElement('table');
    t.className = 'trace';
    t.innerHTML = '<tr>' + (number ? '<th>#</th>' : '') + cols.map((c) => '<th>' + c + '</th>').join('') + '</tr>';
    rows.forEach((r, i) => {
      const tr = t.insertRow();
      tr.dataset.step = i + 1;
      if (i + 1 === step) tr.className = 'current';
      if (number) tr.insertCell().textContent = i + 1;
      for (const c of cols) tr.insertCell().textContent = r[c] === null ? nulls : cell(r[c]);
      if (onPick) tr.onclick = () => onPick(i + 1);
    });
    container.textContent = '';
    container.appendChild(t);
    // A scrolling container keeps the current row in sight.
    const cur = t.querySelector('tr.current');
    if (cur && container.scrollHeight > container.clientHeight) {
      const top = cur.offsetTop - container.offsetTop - t.offsetTop;
      if (top < container.scrollTop || top + cur.offsetHeight > container.scrollTop + container.clientHeight) {
        container.scrollTop = Math.max(0, top - container.clientHeight / 2);
      }
    }
    return t;
  }
  // A PNG the command wrote into the page's file system, as an image (decoded by the browser).
  async function pngImage(bytes) {
    const bitmap = await createImageBitmap(new Blob([bytes], { type: 'image/png' }));
    return bitmap;
  }
  function pngUrl(bytes, previous) {
    if (previous) URL.revokeObjectURL(previous);
    return URL.createObjectURL(new Blob([bytes], { type: 'image/png' }));
  }
  // Fills a <select> once with its options and sets its value.
  function options(sel, list, value) {
    if (sel.dataset.options !== list.join()) {
      sel.textContent = '';
      for (const o of list) sel.add(new Option(o, o));
      sel.dataset.options = list.join();
    }
    sel.value = list.includes(value) ? value : list[0];
    return sel.value;
  }
  // A text field that shows the state unless it is being edited.
  function field(id, value) {
    if (document.activeElement !== $(id)) $(id).value = value;
  }

  // Turning a view by dragging its picture: the state's `from` (the direction toward the eye, as
  // "x,y,z") gets a new azimuth about y and elevation; committed when the drag ends.
  function orbitFrom(page, img) {
    let start = null;
    img.addEventListener('pointerdown', (e) => {
      const [x, y, z] = page.get().from.split(',').map(Number);
      start = { px: e.clientX, py: e.clientY, az: Math.atan2(x, z), el: Math.atan2(y, Math.hypot(x, z)), r: Math.hypot(x, y, z) || 1 };
      img.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    img.addEventListener('pointermove', (e) => {
      if (!start) return;
      const az = start.az - (e.clientX - start.px) * 0.01;
      const el = Math.max(-1.5, Math.min(1.5, start.el + (e.clientY - start.py) * 0.01));
      const round = (v) => Math.round(v * 1000) / 1000;
      const from = [start.r * Math.cos(el) * Math.sin(az), start.r * Math.sin(el), start.r * Math.cos(el) * Math.cos(az)].map(round).join(',');
      if (from !== page.get().from) page.replace({ from });
    });
    const stop = () => { if (start) { start = null; page.commit(); } };
    img.addEventListener('pointerup', stop);
    img.addEventListener('pointercancel', stop);
  }

  window.Kit = {
    $, PageState, Lane, runJson, parseKeepingNumbers, CliNumber, commandLine, stepper, keyboard,
    view, toScreen, toWorld, toLattice, drawGrid, fillCell, path, dot, label, draggable, canvasPosition,
    cell, traceTable, pngImage, pngUrl, options, field, orbitFrom,
  };
})();
