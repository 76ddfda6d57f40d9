// Clipping: `softgfx clip line|polygon ... --trace --json` on a draggable window and subject,
// the visible part drawn and the trace stepped row by row.  The page computes nothing: the
// result, the outcodes, the t values and each pass's output are the CLI's.
'use strict';
(function () {
  const ALGOS = { line: ['cohen-sutherland', 'liang-barsky'], polygon: ['sutherland-hodgman', 'weiler-atherton'] };
  const SUBJECT = { line: '-2,1 9,6', polygon: '-1,1 5,1 5,7 2,3' };
  const $ = (id) => document.getElementById(id);
  const page = new PageState({ mode: 'line', algo: 'cohen-sutherland', w: '0,0,6,5', s: SUBJECT.line, step: 0 }, render);
  let result = null;
  let busy = false, next = null;
  let playing = null;
  const SCALE = 40, OX = 160, OY = 360;  // lattice unit in pixels; screen position of (0, 0)

  const points = (s) => s.trim().split(/\s+/).map((p) => p.split(',').map(Number));
  const win = (s) => s.w.split(',').map(Number);
  function args(s) {
    const w = win(s).map(String);
    if (s.mode === 'line') {
      const [[x0, y0], [x1, y1]] = points(s.s);
      return ['clip', 'line', String(x0), String(y0), String(x1), String(y1), '--window', ...w, '--algo', s.algo, '--trace', '--json'];
    }
    return ['clip', 'polygon', s.s, '--window', ...w, '--algo', s.algo, '--trace', '--json'];
  }

  async function pump() {
    if (!next) return;
    const a = next;
    next = null;
    busy = true;
    document.body.dataset.busy = '1';
    try {
      const r = await softgfx.run(a);
      result = r.code === 0 ? { args: a, json: JSON.parse(r.stdout) } : { args: a, error: r.stderr.trim() };
    } catch (x) {
      result = { args: a, error: x.message };
    }
    busy = false;
    if (next) pump();
    else document.body.dataset.busy = '';
    draw();
  }
  function render(s) {
    $('mode').value = s.mode;
    const sel = $('algo');
    if (sel.dataset.options !== ALGOS[s.mode].join()) {
      sel.textContent = '';
      for (const o of ALGOS[s.mode]) sel.add(new Option(o, o));
      sel.dataset.options = ALGOS[s.mode].join();
    }
    sel.value = s.algo;
    if (document.activeElement !== $('window')) $('window').value = s.w;
    if (document.activeElement !== $('subject')) $('subject').value = s.s;
    $('command').textContent = 'softgfx ' + args(s).map((a) => (/\s/.test(a) ? '"' + a + '"' : a)).join(' ');
    next = args(s);
    if (!busy) pump();
    draw();
  }

  const scr = (x, y) => [OX + x * SCALE, OY - y * SCALE];
  const lat = (px, py) => [Math.round((px - OX) / SCALE), Math.round((OY - py) / SCALE)];
  function poly(g, pts, close) {
    g.beginPath();
    pts.forEach((p, i) => (i ? g.lineTo(...scr(...p)) : g.moveTo(...scr(...p))));
    if (close) g.closePath();
  }
  function dot(g, p, color, r = 5) {
    g.fillStyle = color;
    g.beginPath();
    g.arc(...scr(p[0], p[1]), r, 0, 2 * Math.PI);
    g.fill();
  }
  const trace = () => (result && result.json && result.json.trace) || [];

  function draw() {
    const s = page.get();
    const canvas = $('canvas');
    const g = canvas.getContext('2d');
    g.fillStyle = '#fff';
    g.fillRect(0, 0, canvas.width, canvas.height);
    g.strokeStyle = '#eee';
    for (let x = -10; x <= 20; ++x) { g.beginPath(); g.moveTo(...scr(x, -10)); g.lineTo(...scr(x, 20)); g.stroke(); }
    for (let y = -10; y <= 20; ++y) { g.beginPath(); g.moveTo(...scr(-10, y)); g.lineTo(...scr(20, y)); g.stroke(); }
    g.strokeStyle = '#aaa';
    g.beginPath(); g.moveTo(...scr(0, -10)); g.lineTo(...scr(0, 20)); g.moveTo(...scr(-10, 0)); g.lineTo(...scr(20, 0)); g.stroke();
    const [x0, y0, x1, y1] = win(s);
    g.fillStyle = 'rgba(40, 90, 200, 0.08)';
    g.fillRect(...scr(x0, y1), (x1 - x0) * SCALE, (y1 - y0) * SCALE);
    g.strokeStyle = '#2a62c9';
    g.lineWidth = 2;
    g.strokeRect(...scr(x0, y1), (x1 - x0) * SCALE, (y1 - y0) * SCALE);
    const subj = points(s.s);
    g.strokeStyle = '#888';
    g.setLineDash([6, 4]);
    poly(g, subj, s.mode === 'polygon');
    g.stroke();
    g.setLineDash([]);
    $('error').textContent = result && result.error ? result.error : '';
    const rows = trace();
    const step = Math.min(s.step, rows.length);
    const j = result && result.json;
    const finished = step >= rows.length;
    if (j && finished) {
      g.strokeStyle = '#d0201b';
      g.lineWidth = 4;
      if (s.mode === 'line' && j.visible) {
        const q = j.segment;
        poly(g, [[q[0], q[1]], [q[2], q[3]]], false);
        g.stroke();
      } else if (s.mode === 'polygon') {
        const polys = j.polygons || (j.polygon && j.polygon.length ? [j.polygon] : []);
        g.fillStyle = 'rgba(208, 32, 27, 0.2)';
        for (const p of polys) { poly(g, p, true); g.fill(); g.stroke(); }
      }
    }
    // The current row's points: the end points of the iteration, the crossing, a pass's output.
    if (step > 0) {
      const row = rows[step - 1];
      g.lineWidth = 3;
      if (row.p0 && row.p1) {
        g.strokeStyle = '#f0b400';
        poly(g, [row.p0, row.p1], false);
        g.stroke();
      }
      if (row.s && row.p && Array.isArray(row.s)) {
        g.strokeStyle = '#f0b400';
        poly(g, [row.s, row.p], false);
        g.stroke();
      }
      for (const key of ['point', 'crossing']) if (Array.isArray(row[key])) dot(g, row[key], '#222', 6);
    }
    for (const p of subj) dot(g, p, '#e07b00');
    for (const p of [[x0, y0], [x1, y1], [x0, y1], [x1, y0]]) dot(g, p, '#2a62c9', 4);
    if (j) {
      $('result').textContent = s.mode === 'line'
        ? (j.visible ? 'visible: (' + j.segment.slice(0, 2).join(', ') + ') → (' + j.segment.slice(2).join(', ') + ')' : 'not visible')
        : (j.polygons ? j.polygons.length + ' polygon(s)' : (j.polygon || []).length + ' vertices');
    }
    drawTable(rows, step);
  }

  function cell(v) {
    if (v === null || v === undefined) return '';
    if (Array.isArray(v)) return '(' + v.map(cell).join(', ') + ')';
    return String(v);
  }
  function drawTable(rows, step) {
    $('scrub').max = rows.length;
    $('scrub').value = step;
    $('stepLabel').textContent = 'step ' + step + ' of ' + rows.length;
    const cols = [];
    for (const r of rows) for (const k of Object.keys(r)) if (!cols.includes(k)) cols.push(k);
    const t = document.createElement('table');
    t.className = 'trace';
    t.innerHTML = '<tr><th>#</th>' + cols.map((c) => '<th>' + c + '</th>').join('') + '</tr>';
    rows.forEach((r, i) => {
      const tr = t.insertRow();
      if (i + 1 === step) tr.className = 'current';
      tr.insertCell().textContent = i + 1;
      for (const c of cols) tr.insertCell().textContent = cell(r[c]);
      tr.onclick = () => page.commit({ step: i + 1 });
    });
    $('table').textContent = '';
    $('table').appendChild(t);
  }

  function setStep(k) { page.replace({ step: Math.max(0, Math.min(trace().length, k)) }); }
  function togglePlay() {
    if (playing) { clearInterval(playing); playing = null; $('play').textContent = 'Play'; return; }
    if (page.get().step >= trace().length) setStep(0);
    $('play').textContent = 'Pause';
    playing = setInterval(() => (page.get().step >= trace().length ? togglePlay() : setStep(page.get().step + 1)), 600);
  }
  $('mode').onchange = (e) => page.commit({ mode: e.target.value, algo: ALGOS[e.target.value][0], s: SUBJECT[e.target.value], step: 0 });
  $('algo').onchange = (e) => page.commit({ algo: e.target.value, step: 0 });
  $('window').onchange = (e) => page.commit({ w: e.target.value.replace(/\s+/g, ''), step: 0 });
  $('subject').onchange = (e) => page.commit({ s: e.target.value.trim(), step: 0 });
  $('undo').onclick = () => page.undo();
  $('redo').onclick = () => page.redo();
  $('first').onclick = () => setStep(0);
  $('last').onclick = () => setStep(trace().length);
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
    else if (e.key === 'End') setStep(trace().length);
    else if (e.key === ' ') { e.preventDefault(); togglePlay(); }
  });

  // Dragging (pointer events: mouse, pen, touch): a subject vertex or a window corner, snapped
  // to the integer lattice.
  const canvas = $('canvas');
  let drag = null;
  const pos = (e) => {
    const r = canvas.getBoundingClientRect();
    return [(e.clientX - r.left) * canvas.width / r.width, (e.clientY - r.top) * canvas.height / r.height];
  };
  canvas.addEventListener('pointerdown', (e) => {
    const s = page.get();
    const [px, py] = pos(e);
    const [x0, y0, x1, y1] = win(s);
    const cands = points(s.s).map((p, i) => ({ p, kind: 'subject', i }));
    [[x0, y0, 0, 1], [x1, y1, 2, 3], [x0, y1, 0, 3], [x1, y0, 2, 1]].forEach((c) => cands.push({ p: c, kind: 'window', ix: c[2], iy: c[3] }));
    let best = null;
    for (const c of cands) {
      const [sx, sy] = scr(c.p[0], c.p[1]);
      const d = Math.hypot(sx - px, sy - py);
      if (d < 14 && (!best || d < best.d)) best = { ...c, d };
    }
    if (!best) return;
    drag = best;
    canvas.setPointerCapture(e.pointerId);
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag) return;
    const [x, y] = lat(...pos(e));
    const s = page.get();
    if (drag.kind === 'subject') {
      const pts = points(s.s);
      pts[drag.i] = [x, y];
      const v = pts.map((p) => p.join(',')).join(' ');
      if (v !== s.s) page.replace({ s: v, step: 0 });
    } else {
      const w = win(s);
      w[drag.ix] = x;
      w[drag.iy] = y;
      const v = w.join(',');
      if (v !== s.w) page.replace({ w: v, step: 0 });
    }
  });
  const end = () => { if (drag) { drag = null; page.commit(); } };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);

  softgfx.ready.then(() => render(page.get()));
})();
