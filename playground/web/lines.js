// Lines, circles, ellipses: the pixels and the decision table of `softgfx draw ... --trace --json`
// for two algorithms, on a zoomable lattice with draggable handles and a step-by-step replay.
// Nothing is computed here but the drawing: every pixel and table value comes from run().
'use strict';
(function () {
  const ALGOS = { line: ['bresenham', 'dda'], circle: ['midpoint', 'explicit', 'polygon'], ellipse: ['midpoint'] };
  const DEFAULT_PARAMS = { line: '0,0,12,5', circle: '0,0,8', ellipse: '0,0,10,6' };
  const $ = (id) => document.getElementById(id);
  const page = new PageState({ primitive: 'line', a: 'bresenham', b: 'dda', p: '0,0,12,5', step: 0, zoom: 28 }, render);
  let results = { A: null, B: null };
  let playing = null;

  function params(s) { return s.p.split(',').map((v) => Math.round(Number(v))); }
  function commandArgs(s, algo) {
    return ['draw', s.primitive, ...params(s).map(String), '--algo', algo, '--trace', '--json'];
  }

  // One run in flight per pane; while a drag moves faster than the CLI, only the latest waits.
  const lanes = { A: { busy: false, next: null }, B: { busy: false, next: null } };
  function schedule(lane, args) {
    const l = lanes[lane];
    l.next = args;
    if (!l.busy) pump(lane);
  }
  async function pump(lane) {
    const l = lanes[lane];
    if (!l.next) return;
    const args = l.next;
    l.next = null;
    l.busy = true;
    try {
      const r = await softgfx.run(args);
      results[lane] = r.code === 0 ? { args, json: parseKeepingNumbers(r.stdout) } : { args, error: r.stderr.trim() };
    } catch (x) {
      results[lane] = { args, error: x.message };
    }
    l.busy = false;
    if (l.next) pump(lane);
    draw();
    document.body.dataset.busy = lanes.A.busy || lanes.B.busy || lanes.A.next || lanes.B.next ? '1' : '';
  }

  // JSON with each number's text as the CLI printed it (where the browser gives the source text),
  // so that the table shows the library's own digits.
  function parseKeepingNumbers(text) {
    return JSON.parse(text, (k, v, context) =>
      typeof v === 'number' && k !== '' && context && context.source ? new CliNumber(v, context.source) : v);
  }
  class CliNumber {
    constructor(v, text) { this.v = v; this.text = text; }
    valueOf() { return this.v; }
    toString() { return this.text; }
    toJSON() { return this.v; }
  }

  function render(s) {
    $('primitive').value = s.primitive;
    fillSelect($('algoA'), ALGOS[s.primitive], s.a);
    fillSelect($('algoB'), ['(none)', ...ALGOS[s.primitive]], s.b);
    if (document.activeElement !== $('params')) $('params').value = s.p;
    $('zoom').value = s.zoom;
    $('command').textContent = 'softgfx ' + commandArgs(s, s.a).join(' ');
    schedule('A', commandArgs(s, s.a));
    if (s.b && s.b !== '(none)') schedule('B', commandArgs(s, s.b));
    else results.B = null;
    draw();
  }
  function fillSelect(sel, options, value) {
    if (sel.dataset.options !== options.join()) {
      sel.textContent = '';
      for (const o of options) sel.add(new Option(o, o));
      sel.dataset.options = options.join();
    }
    sel.value = options.includes(value) ? value : options[0];
  }

  // ---- drawing -------------------------------------------------------------------------------
  let frozenView = null;  // while dragging, the lattice stays put under the pointer
  function view(canvas, s) {
    if (frozenView) return frozenView;
    const c = s.zoom;
    const q = params(s);
    const cx = s.primitive === 'line' ? (q[0] + q[2]) / 2 : q[0];
    const cy = s.primitive === 'line' ? (q[1] + q[3]) / 2 : q[1];
    return { c, ox: canvas.width / 2 - cx * c, oy: canvas.height / 2 + cy * c };
  }
  const toScreen = (v, x, y) => [v.ox + x * v.c, v.oy - y * v.c];
  const toLattice = (v, px, py) => [Math.round((px - v.ox) / v.c), Math.round((v.oy - py) / v.c)];

  function handles(s) {
    const q = params(s);
    if (s.primitive === 'line') return [[q[0], q[1], 0, 1], [q[2], q[3], 2, 3]];
    if (s.primitive === 'circle') return [[q[0], q[1], 'centre'], [q[0] + q[2], q[1], 'r']];
    return [[q[0], q[1], 'centre'], [q[0] + q[2], q[1], 'a'], [q[0], q[1] + q[3], 'b']];
  }

  function pixelSet(res) {
    return new Set(res && res.json ? res.json.pixels.map((p) => p.join(',')) : []);
  }

  function drawPane(canvas, res, other, s, title) {
    const g = canvas.getContext('2d');
    const v = view(canvas, s);
    g.fillStyle = '#fff';
    g.fillRect(0, 0, canvas.width, canvas.height);
    const x0 = Math.floor(-v.ox / v.c) - 1, x1 = Math.ceil((canvas.width - v.ox) / v.c) + 1;
    const y0 = Math.floor((v.oy - canvas.height) / v.c) - 1, y1 = Math.ceil(v.oy / v.c) + 1;
    g.strokeStyle = '#e3e3e3';
    g.lineWidth = 1;
    for (let x = x0; x <= x1; ++x) { const [sx] = toScreen(v, x - 0.5, 0); g.beginPath(); g.moveTo(sx, 0); g.lineTo(sx, canvas.height); g.stroke(); }
    for (let y = y0; y <= y1; ++y) { const [, sy] = toScreen(v, 0, y - 0.5); g.beginPath(); g.moveTo(0, sy); g.lineTo(canvas.width, sy); g.stroke(); }
    g.strokeStyle = '#999';
    const [ax, ay] = toScreen(v, 0, 0);
    g.beginPath(); g.moveTo(ax, 0); g.lineTo(ax, canvas.height); g.moveTo(0, ay); g.lineTo(canvas.width, ay); g.stroke();
    if (!res) { title.textContent = ''; return; }
    if (res.error) { title.textContent = res.error; return; }
    const j = res.json;
    const trace = j.trace || [];
    const step = Math.min(s.step, trace.length);
    const done = new Set([j.pixels.length ? j.pixels[0].join(',') : '']);
    for (let i = 0; i < step; ++i) done.add(trace[i].x + ',' + trace[i].y);
    const all = step >= trace.length;
    const otherSet = pixelSet(other);
    for (const p of j.pixels) {
      const key = p.join(',');
      const [sx, sy] = toScreen(v, p[0] - 0.5, p[1] + 0.5);
      g.fillStyle = all || done.has(key) ? '#2a62c9' : '#c5d5f2';
      g.fillRect(sx + 1, sy + 1, v.c - 2, v.c - 2);
    }
    if (other && other.json) {
      const mine = pixelSet(res);
      g.strokeStyle = '#e0201b';
      g.lineWidth = 3;
      for (const key of new Set([...mine, ...otherSet])) {
        if (mine.has(key) && otherSet.has(key)) continue;
        const [x, y] = key.split(',').map(Number);
        const [sx, sy] = toScreen(v, x - 0.5, y + 0.5);
        g.strokeRect(sx + 1.5, sy + 1.5, v.c - 3, v.c - 3);
      }
    }
    if (step > 0 && step <= trace.length) {
      const t = trace[step - 1];
      const [sx, sy] = toScreen(v, t.x - 0.5, t.y + 0.5);
      g.strokeStyle = '#f0b400';
      g.lineWidth = 4;
      g.strokeRect(sx, sy, v.c, v.c);
    }
    // The ideal primitive, for reference.
    const q = params(s);
    g.strokeStyle = '#333';
    g.lineWidth = 1.5;
    g.beginPath();
    if (s.primitive === 'line') {
      g.moveTo(...toScreen(v, q[0], q[1]));
      g.lineTo(...toScreen(v, q[2], q[3]));
    } else {
      const [cx, cy] = toScreen(v, q[0], q[1]);
      g.ellipse(cx, cy, Math.abs(q[2]) * v.c, Math.abs(s.primitive === 'circle' ? q[2] : q[3]) * v.c, 0, 0, 2 * Math.PI);
    }
    g.stroke();
    for (const h of handles(s)) {
      const [hx, hy] = toScreen(v, h[0], h[1]);
      g.fillStyle = '#e07b00';
      g.beginPath(); g.arc(hx, hy, Math.max(5, v.c / 4), 0, 2 * Math.PI); g.fill();
    }
    canvas.dataset.view = JSON.stringify(v);
    title.textContent = res.args[res.args.indexOf('--algo') + 1] + ' ' + res.args[1] + ': ' + j.count + ' pixels';
  }

  function draw() {
    const s = page.get();
    drawPane($('canvasA'), results.A, results.B, s, $('titleA'));
    drawPane($('canvasB'), results.B, results.A, s, $('titleB'));
    if (results.A && results.A.json && results.B && results.B.json) {
      const a = pixelSet(results.A), b = pixelSet(results.B);
      const n = [...a].filter((k) => !b.has(k)).length + [...b].filter((k) => !a.has(k)).length;
      $('diff').textContent = n === 0 ? 'The two algorithms draw the same pixels.' : n + ' pixels differ (outlined in red).';
    } else {
      $('diff').textContent = '';
    }
    drawTable(s);
  }

  function drawTable(s) {
    const res = results.A;
    $('error').textContent = res && res.error ? res.error : '';
    const trace = res && res.json ? res.json.trace || [] : [];
    const step = Math.min(s.step, trace.length);
    $('scrub').max = trace.length;
    $('scrub').value = step;
    $('stepLabel').textContent = 'step ' + step + ' of ' + trace.length;
    const cols = [];
    for (const row of trace) for (const k of Object.keys(row)) if (!cols.includes(k)) cols.push(k);
    const order = ['x', 'y', 'd'];
    cols.sort((p, q) => (order.includes(p) ? order.indexOf(p) : 9) - (order.includes(q) ? order.indexOf(q) : 9));
    const table = document.createElement('table');
    table.className = 'trace';
    table.innerHTML = '<tr><th>#</th>' + cols.map((c) => '<th>' + c + '</th>').join('') + '</tr>';
    trace.forEach((row, i) => {
      const tr = table.insertRow();
      tr.dataset.step = i + 1;
      if (i + 1 === step) tr.className = 'current';
      tr.insertCell().textContent = i + 1;
      for (const c of cols) tr.insertCell().textContent = row[c] === undefined ? '' : row[c] === null ? '-' : String(row[c]);
      tr.onclick = () => page.commit({ step: i + 1 });
    });
    $('table').textContent = '';
    $('table').appendChild(table);
    const cur = table.querySelector('tr.current');
    if (cur && playing) cur.scrollIntoView({ block: 'nearest' });
  }

  // ---- interaction ---------------------------------------------------------------------------
  function traceLength() { return results.A && results.A.json ? (results.A.json.trace || []).length : 0; }
  function setStep(k) { page.replace({ step: Math.max(0, Math.min(traceLength(), k)) }); }
  function togglePlay() {
    if (playing) { clearInterval(playing); playing = null; $('play').textContent = 'Play'; return; }
    if (page.get().step >= traceLength()) setStep(0);
    $('play').textContent = 'Pause';
    playing = setInterval(() => {
      if (page.get().step >= traceLength()) { togglePlay(); return; }
      setStep(page.get().step + 1);
    }, 350);
  }

  $('primitive').onchange = (e) => {
    const prim = e.target.value;
    page.commit({ primitive: prim, p: DEFAULT_PARAMS[prim], a: ALGOS[prim][0], b: ALGOS[prim][1] || '(none)', step: 0 });
  };
  $('algoA').onchange = (e) => page.commit({ a: e.target.value });
  $('algoB').onchange = (e) => page.commit({ b: e.target.value });
  $('params').onchange = (e) => page.commit({ p: e.target.value.replace(/\s+/g, ''), step: 0 });
  $('zoom').oninput = (e) => page.replace({ zoom: Number(e.target.value) });
  $('zoom').onchange = (e) => page.commit({ zoom: Number(e.target.value) });
  $('undo').onclick = () => page.undo();
  $('redo').onclick = () => page.redo();
  $('first').onclick = () => setStep(0);
  $('last').onclick = () => setStep(traceLength());
  $('back').onclick = () => setStep(page.get().step - 1);
  $('forward').onclick = () => setStep(page.get().step + 1);
  $('play').onclick = togglePlay;
  $('scrub').oninput = (e) => setStep(Number(e.target.value));
  document.addEventListener('keydown', (e) => {
    if (e.target.tagName === 'INPUT' && e.target.type !== 'range') return;
    const ctrl = e.ctrlKey || e.metaKey;
    if (ctrl && e.key.toLowerCase() === 'z') { e.preventDefault(); if (e.shiftKey) page.redo(); else page.undo(); }
    else if (ctrl && e.key.toLowerCase() === 'y') { e.preventDefault(); page.redo(); }
    else if (e.key === 'ArrowRight') { e.preventDefault(); setStep(page.get().step + 1); }
    else if (e.key === 'ArrowLeft') { e.preventDefault(); setStep(page.get().step - 1); }
    else if (e.key === 'Home') setStep(0);
    else if (e.key === 'End') setStep(traceLength());
    else if (e.key === ' ') { e.preventDefault(); togglePlay(); }
    else if (e.key === '+' || e.key === '=') page.commit({ zoom: Math.min(48, page.get().zoom + 2) });
    else if (e.key === '-') page.commit({ zoom: Math.max(6, page.get().zoom - 2) });
  });

  // Dragging a handle (mouse, pen or touch: pointer events; the canvas has touch-action: none).
  for (const canvas of [$('canvasA'), $('canvasB')]) {
    let drag = null;
    const pos = (e) => {
      const r = canvas.getBoundingClientRect();
      return [(e.clientX - r.left) * canvas.width / r.width, (e.clientY - r.top) * canvas.height / r.height];
    };
    canvas.addEventListener('pointerdown', (e) => {
      const s = page.get();
      const v = view(canvas, s);
      const [px, py] = pos(e);
      let best = null;
      for (const h of handles(s)) {
        const [hx, hy] = toScreen(v, h[0], h[1]);
        const dist = Math.hypot(hx - px, hy - py);
        if (dist < Math.max(12, v.c * 0.7) && (!best || dist < best.dist)) best = { h, dist };
      }
      if (!best) return;
      drag = { h: best.h, v };
      frozenView = v;
      canvas.setPointerCapture(e.pointerId);
      e.preventDefault();
    });
    canvas.addEventListener('pointermove', (e) => {
      if (!drag) return;
      const [px, py] = pos(e);
      const [x, y] = toLattice(drag.v, px, py);
      const q = params(page.get());
      const h = drag.h;
      if (typeof h[2] === 'number') { q[h[2]] = x; q[h[3]] = y; }
      else if (h[2] === 'centre') { q[0] = x; q[1] = y; }
      else if (h[2] === 'r' || h[2] === 'a') q[2] = Math.max(0, Math.abs(x - q[0]));
      else if (h[2] === 'b') q[3] = Math.max(0, Math.abs(y - q[1]));
      const p = q.join(',');
      if (p !== page.get().p) page.replace({ p });
    });
    const end = () => { if (drag) { drag = null; frozenView = null; page.commit(); } };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
  }

  softgfx.ready.then(() => render(page.get()));
})();
