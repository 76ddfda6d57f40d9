// The console of the index page: runs one command and shows its output (and a PNG it wrote).
'use strict';
(function () {
  const form = document.getElementById('console');
  const input = document.getElementById('command');
  const status = document.getElementById('status');
  const params = new URLSearchParams(location.search);
  if (params.has('cmd')) input.value = params.get('cmd');
  document.getElementById('cancel').onclick = () => { softgfx.cancel(); status.textContent = 'cancelled'; };
  form.onsubmit = async (e) => {
    e.preventDefault();
    let args;
    try {
      args = shellWords(input.value.replace(/^\s*softgfx\s+/, ''));
    } catch (x) {
      status.textContent = x.message;
      return;
    }
    history.replaceState(null, '', '?cmd=' + encodeURIComponent(input.value));
    status.textContent = 'running…';
    const t0 = performance.now();
    try {
      const r = await softgfx.run(args);
      status.textContent = 'exit status ' + r.code + ' (' + Math.round(performance.now() - t0) + ' ms)';
      document.getElementById('stdout').textContent = r.stdout;
      document.getElementById('stderr').textContent = r.stderr;
      const pic = document.getElementById('picture');
      pic.textContent = '';
      const o = args.indexOf('-o');
      if (r.code === 0 && o >= 0 && /\.png$/i.test(args[o + 1] || '')) {
        const bytes = await softgfx.readFile(args[o + 1]);
        const img = document.createElement('img');
        img.src = URL.createObjectURL(new Blob([bytes], { type: 'image/png' }));
        pic.appendChild(img);
      }
    } catch (x) {
      status.textContent = x.message;
    }
  };
})();
