// Polygon fill: `softgfx fill polygon ... --trace --json` (edge table, the active edge list of each
// scan line, spans) on draggable vertices, beside the other winding rule; and `softgfx fill flood`
// (seed or boundary fill, 4 or 8 neighbours, a colour or a pattern) on a small image that
// `softgfx render2d` draws from the outline, its runs replayed in the CLI's order from the
// output image.  Nothing is computed here but the drawing.
'use strict';
(function () {
  const K = Kit, $ = K.$;
  const page = new K.PageState({
    mode: 'scan', rule: 'evenodd', p: '2,1 8,14 14,1 0,9 16,9', step: 0,
    kind: 'seed', conn: 4, paint: 'color', seed: '6,5', o: '2,2 20,3 16,15 9,9 4,14',
  }, render);
  const OTHER = { evenodd: 'nonzero', nonzero: 'evenodd' };
  const VA = K.view(24, 36, 430);             // the scan-line lattice, y up
  const VF = K.view(22, 16, 30, true);        // the 24 × 18 image, row 0 at the top
  const IMAGE = { w: 24, h: 18 };
  // The tiles of the pattern fill (drawn by render2d as well), 4 × 4 pixels.
  const TILES = {
    checker: '<rect width="4" height="4" fill="#ffd92f"/><rect width="2" height="2" fill="#1f77b4"/><rect x="2" y="2" width="2" height="2" fill="#1f77b4"/>',
    stripes: '<rect width="4" height="4" fill="#ffffff"/><rect width="4" height="2" fill="#9467bd"/>',
  };
  const results = { A: null, B: null, F: null };
  const lanes = {
    A: new K.Lane((r) => { results.A = r; draw(); }),
    B: new K.Lane((r) => { results.B = r; draw(); }),
    F: new K.Lane((r) => { results.F = r; draw(); }),
  };
  const rows = () => {
    const s = page.get();
    const r = s.mode === 'scan' ? results.A && results.A.json : results.F && results.F.value && results.F.value.json;
    return (r && r.trace) || [];
  };
  const steps = K.stepper(page, () => rows().length, { interval: 300 });
  const points = (t) => t.trim().split(/\s+/).filter(Boolean).map((p) => p.split(',').map(Number));
  const scanArgs = (s, rule, trace) => ['fill', 'polygon', s.p, '--rule', rule, ...(trace ? ['--trace'] : []), '--json'];
  const svgOf = (s) => `<svg xmlns="http://www.w3.org/2000/svg" width="${IMAGE.w}" height="${IMAGE.h}">` +
    `<polygon points="${s.o}" fill="none" stroke="#000" stroke-width="1"/><circle cx="12" cy="6" r="2" fill="#2ca02c"/></svg>\n`;
  const tileOf = (name) => `<svg xmlns="http://www.w3.org/2000/svg" width="4" height="4">${TILES[name]}</svg>\n`;
  const paintOf = (s) => (s.kind === 'boundary' ? 'color' : s.paint);
  function floodArgs(s) {
    const [x, y] = s.seed.split(',');
    return ['fill', 'flood', 'fill-in.png', x, y, ...(paintOf(s) === 'color' ? ['--color', '255,0,0'] : ['--pattern', 'fill-tile.png']),
            ...(s.kind === 'boundary' ? ['--boundary', '0,0,0'] : []), '--connectivity', String(s.conn), '-o', 'fill-out.png', '--trace', '--json'];
  }
  // The seed fill's commands: the image and the tile drawn from SVG, then the fill.
  function floodCommands(s) {
    const list = [['render2d', 'fill-outline.svg', '-o', 'fill-in.png', '--background', 'white', '--json']];
    if (paintOf(s) !== 'color') list.push(['render2d', 'fill-tile.svg', '-o', 'fill-tile.png', '--json']);
    list.push(floodArgs(s));
    return list;
  }
  async function floodJob(sg) {
    const s = page.get();
    await sg.writeFile('fill-outline.svg', svgOf(s));
    if (paintOf(s) !== 'color') await sg.writeFile('fill-tile.svg', tileOf(s.paint));
    const list = floodCommands(s);
    let json = null;
    for (const args of list) json = await K.runJson(args);
    const inImg = await K.pngImage(await sg.readFile('fill-in.png'));
    const outImg = await K.pngImage(await sg.readFile('fill-out.png'));
    return { json, inImg, outImg, list };
  }

  function render(s) {
    $('mode').value = s.mode;
    $('scanTools').hidden = s.mode !== 'scan';
    $('floodTools').hidden = s.mode === 'scan';
    $('paneB').hidden = s.mode !== 'scan';
    $('edgePane').hidden = s.mode !== 'scan';
    $('rule').value = s.rule;
    $('kind').value = s.kind;
    $('conn').value = String(s.conn);
    // The boundary fill paints a colour only (the CLI says so).
    $('paint').value = s.kind === 'boundary' ? 'color' : s.paint;
    $('paint').disabled = s.kind === 'boundary';
    K.field('points', s.p);
    K.field('seed', s.seed);
    K.field('outline', s.o);
    if (s.mode === 'scan') {
      $('command').textContent = K.commandLine(scanArgs(s, s.rule, true));
      $('commands').textContent = K.commandLine(scanArgs(s, s.rule, true));
      $('commands').dataset.json = JSON.stringify([scanArgs(s, s.rule, true)]);
      lanes.A.request(scanArgs(s, s.rule, true));
      lanes.B.request(scanArgs(s, OTHER[s.rule], false));
    } else {
      const list = floodCommands(s);
      $('command').textContent = K.commandLine(list[list.length - 1]);
      $('commands').textContent = '# fill-outline.svg:\n' + svgOf(s) + (paintOf(s) !== 'color' ? '# fill-tile.svg:\n' + tileOf(s.paint) : '') +
        list.map(K.commandLine).join('\n');
      $('commands').dataset.json = JSON.stringify(list);
      lanes.F.request(floodJob);
    }
    draw();
  }

  // ---- scan-line fill ------------------------------------------------------------------------
  const pixelsOf = (json) => {
    const set = new Set();
    for (const [y, x0, x1] of json.spans) for (let x = x0; x <= x1; ++x) set.add(x + ',' + y);
    return set;
  };
  function drawScan(s, step) {
    const res = results.A, g = $('canvasA').getContext('2d');
    K.drawGrid(g, VA, { cells: true, color: '#e3e3e3' });
    const trace = rows();
    const j = res && res.json;
    const cur = step > 0 ? trace[step - 1] : null;
    if (j) {
      const done = new Set();
      const all = step >= trace.length;
      for (let i = 0; i < step; ++i) {
        const r = trace[i];
        if (r.entry === 'span') for (let x = r.first; x <= r.last; ++x) done.add(x + ',' + r.y);
      }
      if (cur) {
        const [, sy] = K.toScreen(VA, 0, cur.y + 0.5);
        g.fillStyle = 'rgba(240, 180, 0, 0.18)';
        g.fillRect(0, sy, g.canvas.width, VA.c);
      }
      for (const key of pixelsOf(j)) {
        const [x, y] = key.split(',').map(Number);
        K.fillCell(g, VA, x, y, all || done.has(key) ? '#2a62c9' : '#c5d5f2');
      }
      if (results.B && results.B.json) outlineDifferences(g, pixelsOf(j), pixelsOf(results.B.json));
      // The current scan line's crossings so far: x on the edge, the first pixel at or right of it.
      if (cur) {
        for (let i = 0; i < step; ++i) {
          const r = trace[i];
          if (r.entry !== 'crossing' || Number(r.y) !== Number(cur.y)) continue;
          const [sx, sy] = K.toScreen(VA, r.pixel - 0.5, r.y + 0.5);
          g.strokeStyle = i === step - 1 ? '#f0b400' : '#b07800';
          g.lineWidth = i === step - 1 ? 4 : 2;
          g.strokeRect(sx, sy, VA.c, VA.c);
          K.dot(g, VA, [Number(r.x), Number(r.y)], '#222', 4);
          K.label(g, VA, [Number(r.x), Number(r.y)], 'e' + r.edge, '#222', -16, -6);
        }
        if (cur.entry === 'span') {
          const [sx, sy] = K.toScreen(VA, cur.first - 0.5, cur.y + 0.5);
          g.strokeStyle = '#f0b400';
          g.lineWidth = 4;
          g.strokeRect(sx, sy, (cur.last - cur.first + 1) * VA.c, VA.c);
        }
      }
    }
    drawOutline(g, VA, points(s.p));
    g.canvas.dataset.view = JSON.stringify(VA);
    $('titleA').textContent = res && res.error ? res.error : j ? s.rule + ': ' + j.count + ' pixels in ' + j.spans.length + ' spans' : '';
    // The other rule, whole.
    const gb = $('canvasB').getContext('2d');
    K.drawGrid(gb, VA, { cells: true, color: '#e3e3e3' });
    const jb = results.B && results.B.json;
    if (jb) {
      for (const key of pixelsOf(jb)) { const [x, y] = key.split(',').map(Number); K.fillCell(gb, VA, x, y, '#2a62c9'); }
      if (j) outlineDifferences(gb, pixelsOf(jb), pixelsOf(j));
    }
    drawOutline(gb, VA, points(s.p));
    gb.canvas.dataset.view = JSON.stringify(VA);
    $('titleB').textContent = results.B && results.B.error ? results.B.error : jb ? OTHER[s.rule] + ': ' + jb.count + ' pixels' : '';
    if (j && jb) {
      const a = pixelsOf(j), b = pixelsOf(jb);
      const n = [...a].filter((k) => !b.has(k)).length + [...b].filter((k) => !a.has(k)).length;
      $('diff').textContent = n === 0 ? 'Both rules fill the same pixels.' : n + ' pixels differ (outlined in red).';
    }
    // The tables: the edge table with the current row's edge, and the scan lines.
    const edges = (j && j.trace_edges) || [];
    const at = cur && cur.edge !== undefined ? edges.findIndex((e) => Number(e.edge) === Number(cur.edge)) + 1 : 0;
    K.traceTable($('edges'), edges, at, { number: false, columns: ['edge', 'ymin', 'ymax', 'x_at_ymin', 'inv_slope', 'winding', 'first_line', 'last_line', 'x_first'] });
    $('traceTitle').textContent = 'Scan lines: the active edge list (crossing rows) and the spans' + (j && j.trace_cut ? ' (the trace was cut)' : '');
    $('now').textContent = !cur ? '' : cur.entry === 'span'
      ? `scan line y = ${cur.y}: span x = ${cur.first} .. ${cur.last}`
      : `scan line y = ${cur.y}: edge e${cur.edge} crosses at x = ${cur.x}, first pixel ${cur.pixel}, crossings so far ${cur.count}, winding ${cur.winding}` +
        (cur.next_x !== undefined ? `; on the next line x = ${cur.next_x}` : '; the edge leaves the list');
    return trace;
  }
  function outlineDifferences(g, mine, other) {
    g.strokeStyle = '#e0201b';
    g.lineWidth = 3;
    for (const key of new Set([...mine, ...other])) {
      if (mine.has(key) && other.has(key)) continue;
      const [x, y] = key.split(',').map(Number);
      const [sx, sy] = K.toScreen(VA, x - 0.5, y + 0.5);
      g.strokeRect(sx + 1.5, sy + 1.5, VA.c - 3, VA.c - 3);
    }
  }
  function drawOutline(g, v, pts) {
    g.strokeStyle = '#333';
    g.lineWidth = 1.5;
    K.path(g, v, pts, true);
    g.stroke();
    pts.forEach((p, i) => { K.dot(g, v, p, '#e07b00', 6); K.label(g, v, p, 'v' + i, '#a05000'); });
  }

  // ---- seed and boundary fill ----------------------------------------------------------------
  function drawFlood(s, step) {
    const g = $('canvasA').getContext('2d');
    g.fillStyle = '#fff';
    g.fillRect(0, 0, g.canvas.width, g.canvas.height);
    g.imageSmoothingEnabled = false;
    const res = results.F && results.F.value;
    const trace = rows();
    const z = VF.c;
    if (res) {
      g.drawImage(res.inImg, VF.ox, VF.oy, IMAGE.w * z, IMAGE.h * z);
      const j = res.json;
      if (step >= trace.length) {
        g.drawImage(res.outImg, VF.ox, VF.oy, IMAGE.w * z, IMAGE.h * z);
      } else {
        for (let i = 0; i < step; ++i) {
          const r = trace[i];
          if (r.action !== 'fill') continue;
          const n = r.x_last - r.x_first + 1;
          g.drawImage(res.outImg, r.x_first, r.y, n, 1, VF.ox + r.x_first * z, VF.oy + r.y * z, n * z, z);
        }
      }
      const cur = step > 0 ? trace[step - 1] : null;
      if (cur) {
        g.strokeStyle = cur.action === 'fill' ? '#f0b400' : cur.action === 'push' ? '#1a9641' : '#7b3294';
        g.lineWidth = 3;
        g.setLineDash(cur.action === 'fill' ? [] : [5, 3]);
        g.strokeRect(VF.ox + cur.x_first * z, VF.oy + cur.y * z, (cur.x_last - cur.x_first + 1) * z, z);
        g.setLineDash([]);
        $('now').textContent = `step ${cur.step}: ${cur.action} row ${cur.y}, x = ${cur.x_first} .. ${cur.x_last}` +
          (cur.dy !== undefined ? `, going on in direction dy = ${cur.dy}` : '') + `; ${cur.stack} range(s) on the stack`;
      } else {
        $('now').textContent = '';
      }
      $('titleA').textContent = `${j.mode} fill, ${j.connectivity}-connected: ${j.pixels} pixels in ${j.runs} runs` + (j.trace_cut ? ' (the trace was cut)' : '');
    } else {
      $('titleA').textContent = results.F && results.F.error ? results.F.error : '';
    }
    g.strokeStyle = 'rgba(0, 0, 0, 0.12)';
    g.lineWidth = 1;
    g.beginPath();
    for (let x = 0; x <= IMAGE.w; ++x) { g.moveTo(VF.ox + x * z, VF.oy); g.lineTo(VF.ox + x * z, VF.oy + IMAGE.h * z); }
    for (let y = 0; y <= IMAGE.h; ++y) { g.moveTo(VF.ox, VF.oy + y * z); g.lineTo(VF.ox + IMAGE.w * z, VF.oy + y * z); }
    g.stroke();
    // The outline's corners (drag them) and the seed (click a pixel).
    const pts = points(s.o);
    g.strokeStyle = 'rgba(224, 123, 0, 0.6)';
    K.path(g, VF, pts, true);
    g.stroke();
    for (const p of pts) K.dot(g, VF, p, '#e07b00', 5);
    const [sx, sy] = s.seed.split(',').map(Number);
    g.strokeStyle = '#000';
    g.lineWidth = 2;
    const cx = VF.ox + (sx + 0.5) * z, cy = VF.oy + (sy + 0.5) * z;
    g.beginPath(); g.moveTo(cx - 6, cy - 6); g.lineTo(cx + 6, cy + 6); g.moveTo(cx + 6, cy - 6); g.lineTo(cx - 6, cy + 6); g.stroke();
    g.canvas.dataset.view = JSON.stringify(VF);
    $('traceTitle').textContent = 'Visiting order: runs filled, ranges pushed and popped (row 0 at the top)';
    return trace;
  }

  function draw() {
    const s = page.get();
    const step = steps.show();
    const trace = s.mode === 'scan' ? drawScan(s, step) : drawFlood(s, step);
    const failed = (s.mode === 'scan' ? [results.A, results.B] : [results.F]).find((r) => r && r.error);
    $('error').textContent = failed ? failed.error : '';
    const t = K.traceTable($('table'), trace, step, {
      onPick: (k) => page.commit({ step: k }),
      columns: s.mode === 'scan' ? ['y', 'entry', 'edge', 'x', 'pixel', 'count', 'winding', 'next_x', 'first', 'last'] : ['step', 'action', 'y', 'x_first', 'x_last', 'dy', 'stack'],
    });
    const cur = t.querySelector('tr.current');
    if (cur && steps.playing) cur.scrollIntoView({ block: 'nearest' });
  }

  // ---- interaction ---------------------------------------------------------------------------
  $('mode').onchange = (e) => page.commit({ mode: e.target.value, step: 0 });
  $('rule').onchange = (e) => page.commit({ rule: e.target.value, step: 0 });
  $('kind').onchange = (e) => page.commit({ kind: e.target.value, step: 0 });
  $('conn').onchange = (e) => page.commit({ conn: Number(e.target.value), step: 0 });
  $('paint').onchange = (e) => page.commit({ paint: e.target.value, step: 0 });
  $('points').onchange = (e) => page.commit({ p: e.target.value.trim(), step: 0 });
  $('seed').onchange = (e) => page.commit({ seed: e.target.value.replace(/\s+/g, ''), step: 0 });
  $('outline').onchange = (e) => page.commit({ o: e.target.value.trim(), step: 0 });
  const removeLast = () => {
    const pts = points(page.get().p);
    if (pts.length > 3) page.commit({ p: pts.slice(0, -1).map((p) => p.join(',')).join(' '), step: 0 });
  };
  $('removeLast').onclick = removeLast;
  K.keyboard(page, steps, { Backspace: () => { if (page.get().mode === 'scan') removeLast(); } });

  // Scan-line: drag a vertex or click the lattice to add one.  Seed fill: drag an outline corner
  // or click a pixel for the seed.
  const setPoints = (key, pts) => {
    const v = pts.map((p) => p.join(',')).join(' ');
    if (v !== page.get()[key]) page.replace({ [key]: v, step: 0 });
  };
  K.draggable($('canvasA'), {
    view: () => (page.get().mode === 'scan' ? VA : VF),
    snap: false,
    handles: () => points(page.get().mode === 'scan' ? page.get().p : page.get().o).map((p, i) => ({ x: p[0], y: p[1], i })),
    move(h, x, y) {
      const s = page.get();
      const key = s.mode === 'scan' ? 'p' : 'o';
      const pts = points(s[key]);
      pts[h.i] = s.mode === 'scan' ? [Math.round(x), Math.round(y)]
        : [Math.max(0, Math.min(IMAGE.w, Math.round(x))), Math.max(0, Math.min(IMAGE.h, Math.round(y)))];
      setPoints(key, pts);
    },
    end: () => page.commit(),
    add(x, y) {
      const s = page.get();
      if (s.mode === 'scan') page.commit({ p: s.p + ' ' + Math.round(x) + ',' + Math.round(y), step: 0 });
      else if (x >= 0 && y >= 0 && x < IMAGE.w && y < IMAGE.h) page.commit({ seed: Math.floor(x) + ',' + Math.floor(y), step: 0 });
    },
  });

  softgfx.ready.then(() => render(page.get()));
})();
