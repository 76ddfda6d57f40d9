// usage: node shot.mjs 'page.html?...' out.png [keys...]
import { launch, openPage, serve, settled } from '/work/wt-pg/playground/tests/harness.mjs';
const [name, out, ...keys] = process.argv.slice(2);
const server = await serve();
const base = `http://127.0.0.1:${server.address().port}/`;
const browser = await launch();
const { page, errors } = await openPage(browser, base, name);
await settled(page);
for (const k of keys) { await page.keyboard.press(k); }
await settled(page);
await page.screenshot({ path: out, fullPage: true });
console.log('errors:', errors);
await browser.close(); server.close();
