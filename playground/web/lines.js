// Lines, circles, ellipses: the pixels and the decision table of `softgfx draw ... --trace --json`
// for two algorithms, on a zoomable lattice with draggable handles and a step-by-step replay.
// Nothing is computed here but the drawing: every pixel and table value comes from run().
'use strict';
(function () {
  const K = Kit, $ = K.$;
  const ALGOS = { line: ['bresenham', 'dda'], circle: ['midpoint', 'explicit', 'polygon'], ellipse: ['midpoint'] };
  const DEFAULT_PARAMS = { line: '0,0,12,5', circle: '0,0,8', ellipse: '0,0,10,6' };
  const page = new K.PageState({ primitive: 'line', a: 'bresenham', b: 'dda', p: '0,0,12,5', step: 0, zoom: 28 }, render);
  const results = { A: null, B: null };
  const lanes = { A: new K.Lane((r) => { results.A = r; draw(); }), B: new K.Lane((r) => { results.B = r; draw(); }) };
  const traceLength = () => (results.A && results.A.json ? (results.A.json.trace || []).length : 0);
  const steps = K.stepper(page, traceLength, { interval: 350 });

  function params(s) { return s.p.split(',').map((v) => Math.round(Number(v))); }
  function commandArgs(s, algo) {
    return ['draw', s.primitive, ...params(s).map(String), '--algo', algo, '--trace', '--json'];
  }

  function render(s) {
    $('primitive').value = s.primitive;
    K.options($('algoA'), ALGOS[s.primitive], s.a);
    K.options($('algoB'), ['(none)', ...ALGOS[s.primitive]], s.b);
    K.field('params', s.p);
    $('zoom').value = s.zoom;
    $('command').textContent = K.commandLine(commandArgs(s, s.a));
    lanes.A.request(commandArgs(s, s.a));
    if (s.b && s.b !== '(none)') lanes.B.request(commandArgs(s, s.b));
    else results.B = null;
    draw();
  }

  // ---- drawing -------------------------------------------------------------------------------
  let drags = [];  // while dragging, the lattice stays put under the pointer
  function view(canvas) {
    for (const d of drags) if (d.view) return d.view;
    const s = page.get();
    const q = params(s);
    const cx = s.primitive === 'line' ? (q[0] + q[2]) / 2 : q[0];
    const cy = s.primitive === 'line' ? (q[1] + q[3]) / 2 : q[1];
    return K.view(s.zoom, canvas.width / 2 - cx * s.zoom, canvas.height / 2 + cy * s.zoom);
  }

  function handles() {
    const s = page.get();
    const q = params(s);
    if (s.primitive === 'line') return [{ x: q[0], y: q[1], ix: 0 }, { x: q[2], y: q[3], ix: 2 }];
    if (s.primitive === 'circle') return [{ x: q[0], y: q[1], kind: 'centre' }, { x: q[0] + q[2], y: q[1], kind: 'r' }];
    return [{ x: q[0], y: q[1], kind: 'centre' }, { x: q[0] + q[2], y: q[1], kind: 'a' }, { x: q[0], y: q[1] + q[3], kind: 'b' }];
  }

  function pixelSet(res) {
    return new Set(res && res.json ? res.json.pixels.map((p) => p.join(',')) : []);
  }

  function drawPane(canvas, res, other, s, title) {
    const g = canvas.getContext('2d');
    const v = view(canvas);
    K.drawGrid(g, v, { cells: true, color: '#e3e3e3' });
    if (!res) { title.textContent = ''; return; }
    if (res.error) { title.textContent = res.error; return; }
    const j = res.json;
    const trace = j.trace || [];
    const step = Math.min(s.step, trace.length);
    const done = new Set([j.pixels.length ? j.pixels[0].join(',') : '']);
    for (let i = 0; i < step; ++i) done.add(trace[i].x + ',' + trace[i].y);
    const all = step >= trace.length;
    const otherSet = pixelSet(other);
    for (const p of j.pixels) K.fillCell(g, v, p[0], p[1], all || done.has(p.join(',')) ? '#2a62c9' : '#c5d5f2');
    if (other && other.json) {
      const mine = pixelSet(res);
      g.strokeStyle = '#e0201b';
      g.lineWidth = 3;
      for (const key of new Set([...mine, ...otherSet])) {
        if (mine.has(key) && otherSet.has(key)) continue;
        const [x, y] = key.split(',').map(Number);
        const [sx, sy] = K.toScreen(v, x - 0.5, y + 0.5);
        g.strokeRect(sx + 1.5, sy + 1.5, v.c - 3, v.c - 3);
      }
    }
    if (step > 0 && step <= trace.length) {
      const t = trace[step - 1];
      const [sx, sy] = K.toScreen(v, t.x - 0.5, t.y + 0.5);
      g.strokeStyle = '#f0b400';
      g.lineWidth = 4;
      g.strokeRect(sx, sy, v.c, v.c);
    }
    // The ideal primitive, for reference.
    const q = params(s);
    g.strokeStyle = '#333';
    g.lineWidth = 1.5;
    if (s.primitive === 'line') {
      K.path(g, v, [[q[0], q[1]], [q[2], q[3]]]);
    } else {
      const [cx, cy] = K.toScreen(v, q[0], q[1]);
      g.beginPath();
      g.ellipse(cx, cy, Math.abs(q[2]) * v.c, Math.abs(s.primitive === 'circle' ? q[2] : q[3]) * v.c, 0, 0, 2 * Math.PI);
    }
    g.stroke();
    for (const h of handles()) K.dot(g, v, [h.x, h.y], '#e07b00', Math.max(5, v.c / 4));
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
    const res = results.A;
    $('error').textContent = res && res.error ? res.error : '';
    const trace = res && res.json ? res.json.trace || [] : [];
    const table = K.traceTable($('table'), trace, steps.show(), { columns: ['x', 'y', 'd'], nulls: '-', onPick: (k) => page.commit({ step: k }) });
    const cur = table.querySelector('tr.current');
    if (cur && steps.playing) cur.scrollIntoView({ block: 'nearest' });
  }

  // ---- interaction ---------------------------------------------------------------------------
  $('primitive').onchange = (e) => {
    const prim = e.target.value;
    page.commit({ primitive: prim, p: DEFAULT_PARAMS[prim], a: ALGOS[prim][0], b: ALGOS[prim][1] || '(none)', step: 0 });
  };
  $('algoA').onchange = (e) => page.commit({ a: e.target.value });
  $('algoB').onchange = (e) => page.commit({ b: e.target.value });
  $('params').onchange = (e) => page.commit({ p: e.target.value.replace(/\s+/g, ''), step: 0 });
  $('zoom').oninput = (e) => page.replace({ zoom: Number(e.target.value) });
  $('zoom').onchange = (e) => page.commit({ zoom: Number(e.target.value) });
  K.keyboard(page, steps, {
    '+': () => page.commit({ zoom: Math.min(48, page.get().zoom + 2) }),
    '=': () => page.commit({ zoom: Math.min(48, page.get().zoom + 2) }),
    '-': () => page.commit({ zoom: Math.max(6, page.get().zoom - 2) }),
  });

  // Dragging a handle: an endpoint, the centre, the radius or a semi-axis.
  drags = [$('canvasA'), $('canvasB')].map((canvas) => K.draggable(canvas, {
    view, handles,
    move(h, x, y) {
      const q = params(page.get());
      if (h.ix !== undefined) { q[h.ix] = x; q[h.ix + 1] = y; }
      else if (h.kind === 'centre') { q[0] = x; q[1] = y; }
      else if (h.kind === 'r' || h.kind === 'a') q[2] = Math.abs(x - q[0]);
      else if (h.kind === 'b') q[3] = Math.abs(y - q[1]);
      const p = q.join(',');
      if (p !== page.get().p) page.replace({ p });
    },
    end: () => page.commit(),
  }));

  softgfx.ready.then(() => render(page.get()));
})();
