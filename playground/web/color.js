// Colour models: one colour in RGB, CMY, CMYK, YIQ, HSV and HLS.  The model whose slider moved is
// the source; `softgfx color SPACE:V1,V2,V3 --to OTHER --json` gives every other model's values
// (and the hex code of the swatch).  The page converts nothing itself.
'use strict';
(function () {
  const K = Kit, $ = K.$;
  // Each model's components and ranges, as `softgfx color --help` gives them.
  const MODELS = {
    rgb: [['R', 0, 1], ['G', 0, 1], ['B', 0, 1]],
    cmy: [['C', 0, 1], ['M', 0, 1], ['Y', 0, 1]],
    cmyk: [['C', 0, 1], ['M', 0, 1], ['Y', 0, 1], ['K', 0, 1]],
    yiq: [['Y', 0, 1], ['I', -0.596, 0.596], ['Q', -0.523, 0.523]],
    hsv: [['H', 0, 360], ['S', 0, 1], ['V', 0, 1]],
    hls: [['H', 0, 360], ['L', 0, 1], ['S', 0, 1]],
  };
  const page = new K.PageState({ sp: 'hsv', v: '210,0.5,0.6' }, render);
  let result = null;
  const lane = new K.Lane((r) => { result = r; draw(); });
  const source = (s) => s.sp + ':' + s.v;
  const convert = (s, to) => ['color', source(s), '--to', to, '--json'];
  async function job() {
    const s = page.get();
    const out = {};
    for (const to of [...Object.keys(MODELS), 'hex']) out[to] = await K.runJson(convert(s, to));
    return out;
  }

  // The sliders and number fields, built once.
  for (const [name, comps] of Object.entries(MODELS)) {
    const box = document.createElement('fieldset');
    box.innerHTML = `<legend>${name.toUpperCase()}</legend>`;
    comps.forEach(([label, lo, hi], i) => {
      const row = document.createElement('label');
      row.className = 'component';
      const step = hi - lo >= 100 ? 1 : 0.001;
      row.innerHTML = `<span>${label}</span><input type="range" min="${lo}" max="${hi}" step="${step}" id="${name}-${i}">` +
        `<input type="number" min="${lo}" max="${hi}" step="${step}" id="${name}-${i}-n" aria-label="${name} ${label}">`;
      box.appendChild(row);
    });
    box.insertAdjacentHTML('beforeend', `<div class="cli" id="${name}-cli"></div>`);
    $('pickers').appendChild(box);
    // A moved slider makes its model the source, with the components shown in that model.
    const values = (changed, value) => comps.map((c, j) => (j === changed ? value : $(`${name}-${j}`).dataset.cli ?? $(`${name}-${j}`).value));
    comps.forEach((c, i) => {
      $(`${name}-${i}`).oninput = (e) => page.replace({ sp: name, v: values(i, e.target.value).join(',') });
      $(`${name}-${i}`).onchange = (e) => page.commit({ sp: name, v: values(i, e.target.value).join(',') });
      $(`${name}-${i}-n`).onchange = (e) => page.commit({ sp: name, v: values(i, e.target.value).join(',') });
    });
  }

  function render(s) {
    $('command').textContent = K.commandLine(convert(s, 'rgb'));
    $('commands').textContent = [...Object.keys(MODELS), 'hex'].map((to) => K.commandLine(convert(s, to))).join('\n');
    lane.request(job);
  }

  function draw() {
    $('error').textContent = result && result.error ? result.error : '';
    const r = result && result.value;
    if (!r) return;
    for (const name of Object.keys(MODELS)) {
      const vals = r[name].values;
      vals.forEach((v, i) => {
        const slider = $(`${name}-${i}`), num = $(`${name}-${i}-n`);
        slider.dataset.cli = String(v);
        if (document.activeElement !== slider) slider.value = Number(v);
        if (document.activeElement !== num) num.value = String(v);
      });
      $(`${name}-cli`).textContent = name + ':' + vals.join(',');
    }
    const hex = String(r.hex.values[0]);
    $('swatch').style.background = hex;
    $('hex').textContent = hex;
  }

  K.keyboard(page, null);
  softgfx.ready.then(() => render(page.get()));
})();
