// Clipping: `softgfx clip line|polygon ... --trace --json` on a draggable window (or convex clip
// polygon, for Cyrus–Beck) and subject, the visible part drawn and the trace stepped row by row.
// The page computes nothing: the result, the outcodes, the t values and each pass's output are
// the CLI's.
'use strict';
(function () {
  const K = Kit, $ = K.$;
  const ALGOS = { line: ['cohen-sutherland', 'liang-barsky', 'cyrus-beck'], polygon: ['sutherland-hodgman', 'weiler-atherton'] };
  const SUBJECT = { line: '-2,1 9,6', polygon: '-1,1 5,1 5,7 2,3' };
  const page = new K.PageState({ mode: 'line', algo: 'cohen-sutherland', w: '0,0,6,5', c: '0,0 6,0 8,4 3,7 -1,4', s: SUBJECT.line, step: 0 }, render);
  let result = null;
  const lane = new K.Lane((r) => { result = r; draw(); });
  const trace = () => (result && result.json && result.json.trace) || [];
  const steps = K.stepper(page, () => trace().length, { interval: 600 });
  const V = K.view(40, 160, 360);  // 40 pixels per unit, (0, 0) at (160, 360)

  const points = (s) => s.trim().split(/\s+/).map((p) => p.split(',').map(Number));
  const win = (s) => s.w.split(',').map(Number);
  const cyrusBeck = (s) => s.mode === 'line' && s.algo === 'cyrus-beck';
  function args(s) {
    const w = win(s).map(String);
    const region = cyrusBeck(s) ? ['--polygon', s.c] : ['--window', ...w];
    if (s.mode === 'line') {
      const [[x0, y0], [x1, y1]] = points(s.s);
      return ['clip', 'line', String(x0), String(y0), String(x1), String(y1), ...region, '--algo', s.algo, '--trace', '--json'];
    }
    return ['clip', 'polygon', s.s, ...region, '--algo', s.algo, '--trace', '--json'];
  }

  function render(s) {
    $('mode').value = s.mode;
    K.options($('algo'), ALGOS[s.mode], s.algo);
    $('windowLabel').hidden = cyrusBeck(s);
    $('clipLabel').hidden = !cyrusBeck(s);
    K.field('window', s.w);
    K.field('clipPolygon', s.c);
    K.field('subject', s.s);
    $('command').textContent = K.commandLine(args(s));
    lane.request(args(s));
    draw();
  }

  function draw() {
    const s = page.get();
    const g = $('canvas').getContext('2d');
    K.drawGrid(g, V, { color: '#eee' });
    const [x0, y0, x1, y1] = win(s);
    g.fillStyle = 'rgba(40, 90, 200, 0.08)';
    g.strokeStyle = '#2a62c9';
    g.lineWidth = 2;
    const region = cyrusBeck(s) ? points(s.c) : [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
    K.path(g, V, region, true);
    g.fill();
    g.stroke();
    const subj = points(s.s);
    g.strokeStyle = '#888';
    g.setLineDash([6, 4]);
    K.path(g, V, subj, s.mode === 'polygon');
    g.stroke();
    g.setLineDash([]);
    $('error').textContent = result && result.error ? result.error : '';
    const rows = trace();
    const step = steps.show();
    const j = result && result.json;
    if (j && step >= rows.length) {
      g.strokeStyle = '#d0201b';
      g.lineWidth = 4;
      if (s.mode === 'line' && j.visible) {
        const q = j.segment;
        K.path(g, V, [[q[0], q[1]], [q[2], q[3]]]);
        g.stroke();
      } else if (s.mode === 'polygon') {
        const polys = j.polygons || (j.polygon && j.polygon.length ? [j.polygon] : []);
        g.fillStyle = 'rgba(208, 32, 27, 0.2)';
        for (const p of polys) { K.path(g, V, p, true); g.fill(); g.stroke(); }
      }
    }
    if (s.mode === 'line' && rows.length && rows[0].t !== undefined) drawParameters(g, subj, rows, step, region);
    // The current row's points: the end points of the iteration, the crossing, a pass's output.
    if (step > 0) {
      const row = rows[step - 1];
      g.lineWidth = 3;
      g.strokeStyle = '#f0b400';
      if (row.p0 && row.p1) { K.path(g, V, [row.p0, row.p1]); g.stroke(); }
      if (row.s && row.p && Array.isArray(row.s)) { K.path(g, V, [row.s, row.p]); g.stroke(); }
      for (const key of ['point', 'crossing']) if (Array.isArray(row[key])) K.dot(g, V, row[key], '#222', 6);
    }
    for (const p of subj) K.dot(g, V, p, '#e07b00');
    for (const p of region) K.dot(g, V, p, '#2a62c9', 4);
    if (j) {
      $('result').textContent = s.mode === 'line'
        ? (j.visible ? 'visible: (' + j.segment.slice(0, 2).join(', ') + ') → (' + j.segment.slice(2).join(', ') + ')' : 'not visible')
        : (j.polygons ? j.polygons.length + ' polygon(s)' : (j.polygon || []).length + ' vertices');
      $('tvalues').textContent = j.t_enter !== undefined ? 't entering = ' + j.t_enter + ', t leaving = ' + j.t_leave : '';
    }
    K.traceTable($('table'), rows, step, { onPick: (k) => page.commit({ step: k }) });
  }

  // Liang–Barsky and Cyrus–Beck: the t of each row stepped so far marked on the segment's line
  // P(t) = P0 + t (P1 − P0) (green: potentially entering, red: potentially leaving); for
  // Cyrus–Beck the current edge and its outward normal n as the CLI gives it.
  function drawParameters(g, subj, rows, step, region) {
    const [p0, p1] = subj;
    const at = (t) => [p0[0] + t * (p1[0] - p0[0]), p0[1] + t * (p1[1] - p0[1])];
    for (let i = 0; i < step; ++i) {
      const r = rows[i];
      const entering = r.kind === 'entering' || r.kind === 'PE';
      const t = Number(r.t);
      if (!Number.isFinite(t)) continue;
      const p = at(t);
      K.dot(g, V, p, entering ? '#1a9641' : '#d7191c', i === step - 1 ? 7 : 4);
      K.label(g, V, p, 't=' + (Math.round(t * 1000) / 1000), entering ? '#1a9641' : '#d7191c', 6, i % 2 ? 16 : -8);
    }
    const row = rows[step - 1];
    if (row && row.edge !== undefined && row.normal) {
      const a = region[row.edge], b = region[(row.edge + 1) % region.length];
      g.strokeStyle = '#f0b400';
      g.lineWidth = 4;
      K.path(g, V, [a, b]);
      g.stroke();
      const m = [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2];
      const n = row.normal.map(Number), len = Math.hypot(n[0], n[1]) || 1;
      g.lineWidth = 2;
      K.path(g, V, [m, [m[0] + n[0] / len, m[1] + n[1] / len]]);
      g.stroke();
      K.label(g, V, [m[0] + n[0] / len, m[1] + n[1] / len], 'n', '#b07800', 4, 4);
    }
  }

  $('mode').onchange = (e) => page.commit({ mode: e.target.value, algo: ALGOS[e.target.value][0], s: SUBJECT[e.target.value], step: 0 });
  $('algo').onchange = (e) => page.commit({ algo: e.target.value, step: 0 });
  $('window').onchange = (e) => page.commit({ w: e.target.value.replace(/\s+/g, ''), step: 0 });
  $('clipPolygon').onchange = (e) => page.commit({ c: e.target.value.trim(), step: 0 });
  $('subject').onchange = (e) => page.commit({ s: e.target.value.trim(), step: 0 });
  K.keyboard(page, steps);

  // Dragging a subject vertex, a window corner or a clip polygon vertex, snapped to the lattice.
  K.draggable($('canvas'), {
    view: () => V,
    handles() {
      const s = page.get();
      const hs = points(s.s).map((p, i) => ({ x: p[0], y: p[1], kind: 'subject', i }));
      if (cyrusBeck(s)) {
        points(s.c).forEach((p, i) => hs.push({ x: p[0], y: p[1], kind: 'clip', i }));
      } else {
        const [x0, y0, x1, y1] = win(s);
        for (const c of [[x0, y0, 0, 1], [x1, y1, 2, 3], [x0, y1, 0, 3], [x1, y0, 2, 1]]) hs.push({ x: c[0], y: c[1], kind: 'window', ix: c[2], iy: c[3] });
      }
      return hs;
    },
    move(h, x, y) {
      const s = page.get();
      if (h.kind === 'window') {
        const w = win(s);
        w[h.ix] = x;
        w[h.iy] = y;
        const v = w.join(',');
        if (v !== s.w) page.replace({ w: v, step: 0 });
        return;
      }
      const key = h.kind === 'subject' ? 's' : 'c';
      const pts = points(s[key]);
      pts[h.i] = [x, y];
      const v = pts.map((p) => p.join(',')).join(' ');
      if (v !== s[key]) page.replace({ [key]: v, step: 0 });
    },
    end: () => page.commit(),
  });

  softgfx.ready.then(() => render(page.get()));
})();
