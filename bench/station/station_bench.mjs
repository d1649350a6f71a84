// Station benchmark (not a test): command-to-screen latency and the station's cost per
// connected browser, against a running station (run_station_bench.sh starts one).
//   node station_bench.mjs --port P --station-pid PID --chromium /usr/bin/chromium [--trials 10]
// Latency: in the page, from the keydown handler (performance.now) to the first drawn frame
//   (a) whose command shows the new velocity (browser -> station -> browser) and
//   (b) whose claw has moved 2 mm in the simulation (browser -> station -> DDS -> sim_core ->
//       DDS -> station -> browser, plus the carriage's own acceleration under load).
// Cost: the station's CPU (utime + stime from /proc) over 10 s with 0, 1 and 4 browsers, and
//   the bytes each browser receives per second.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import { pathToFileURL, fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const req = createRequire(path.join(here, '../../tests/station/browser/package.json'));
const puppeteer = (await import(pathToFileURL(req.resolve('puppeteer-core')).href)).default;
const args = Object.fromEntries(process.argv.slice(2).reduce((a, v, i, all) => (i % 2 ? a : [...a, [v.replace(/^--/, ''), all[i + 1]]]), []));
const base = `http://127.0.0.1:${args.port}/`;
const trials = parseInt(args.trials || '10', 10);
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
const tck = 100;  // USER_HZ on Linux
const cpu = () => { const f = fs.readFileSync(`/proc/${args['station-pid']}/stat`, 'utf8').split(') ')[1].split(' '); return (parseInt(f[11], 10) + parseInt(f[12], 10)) / tck; };
const q = (xs, p) => { const s = [...xs].sort((a, b) => a - b); return s[Math.min(s.length - 1, Math.floor(p * s.length))]; };

const browser = await puppeteer.launch({ executablePath: args.chromium, headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--disable-background-timer-throttling', '--disable-renderer-backgrounding'] });
const open = async () => { const p = await browser.newPage(); await p.goto(base, { waitUntil: 'domcontentloaded', timeout: 60000 });
  await p.waitForFunction(() => window.deckhandStation.drawnFrames > 5, { timeout: 60000, polling: 100 }); return p; };

const measure0 = async () => { const c0 = cpu(); const t0 = Date.now(); await sleep(10000); const c = (cpu() - c0) / ((Date.now() - t0) / 1000);
  console.log(`0 browsers: station CPU ${(100 * c).toFixed(1)} % of one core`); return c; };
const base0 = await measure0();
// --- latency
const page = await open();
await page.bringToFront();  // a background tab gets no animation frames
await page.$eval('#take', (b) => b.click());
await page.waitForFunction(() => window.deckhandStation.state.frame.control.holder_session === window.deckhandStation.state.session, { timeout: 10000, polling: 50 })
  .catch(async (e) => { console.log('take control failed; page: ' + JSON.stringify(await page.evaluate(() => { const d = window.deckhandStation; return { frames: d.drawnFrames, ws: d.state.ws.readyState, session: d.state.session, control: d.state.frame.control, log: [...document.querySelectorAll('#log li')].map((li) => li.textContent) }; }))); throw e; });
const echo = [], moved = [];
for (let i = 0; i < trials; i++) {
  const key = i % 2 ? 'ArrowDown' : 'ArrowUp';
  await page.evaluate(() => { window.deckhandStation.benchX0 = window.deckhandStation.state.frame.vs.claw_x_m; });
  await page.keyboard.down(key);
  const r = await page.waitForFunction(() => {
    const d = window.deckhandStation, f = d.state.frame;
    if (d.echoAt === undefined && f.control.cmd.hold === false) d.echoAt = d.lastDrawn.at_ms;
    if (Math.abs(d.lastDrawn.claw_x_m - d.benchX0) > 0.002) {
      const out = [d.echoAt - d.keyDownAt, d.lastDrawn.at_ms - d.keyDownAt]; d.echoAt = undefined; return out;
    }
    return false;
  }, { timeout: 10000, polling: 10 }).then((h) => h.jsonValue(), () => null);
  await page.keyboard.up(key);
  if (r) { echo.push(r[0]); moved.push(r[1]); }
  await page.waitForFunction(() => window.deckhandStation.state.frame.control.cmd.hold, { timeout: 10000, polling: 50 });
  await sleep(700);
}
const fmt = (xs) => `median ${q(xs, 0.5).toFixed(0)} ms, p90 ${q(xs, 0.9).toFixed(0)} ms, max ${Math.max(...xs).toFixed(0)} ms (${xs.length} trials)`;
if (echo.length) console.log('key press -> new command drawn: ' + fmt(echo));
if (moved.length) console.log('key press -> claw moved 2 mm drawn: ' + fmt(moved));
await page.$eval('#release', (b) => b.click());
// --- cost per browser
const measure = async (pages, label) => {
  const b0 = await Promise.all(pages.map((p) => p.evaluate(() => window.deckhandStation.bytesReceived)));
  const c0 = cpu(); const t0 = Date.now();
  await sleep(10000);
  const c1 = cpu(); const dt = (Date.now() - t0) / 1000;
  const b1 = await Promise.all(pages.map((p) => p.evaluate(() => window.deckhandStation.bytesReceived)));
  const kbps = pages.length ? (b1.reduce((a, v, i) => a + v - b0[i], 0) / pages.length / dt / 1024) : 0;
  console.log(`${label}: station CPU ${(100 * (c1 - c0) / dt).toFixed(1)} % of one core, ${kbps.toFixed(1)} KiB/s per browser`);
  return (c1 - c0) / dt;
};
const c0 = base0;
const pages = [page];
const c1 = await measure(pages, '1 browser ');
for (let i = 0; i < 3; i++) pages.push(await open());
const c4 = await measure(pages, '4 browsers');
console.log(`cost per browser: ${(100 * (c4 - c0) / 4).toFixed(2)} % of one core (1 browser: ${(100 * (c1 - c0)).toFixed(2)} %)`);

await browser.close();
