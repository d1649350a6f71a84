// Drives Debian's chromium headless (puppeteer-core) through the station page against a live
// simulation (started by station_browser_test.cpp). Exits 0 when every check passed; prints
// one line per check. Screenshots into --artefacts.
//   node station_browser_test.mjs --port P --token-port P2 --chromium PATH --artefacts DIR --scores DIR
import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const args = Object.fromEntries(process.argv.slice(2).reduce((a, v, i, all) => (i % 2 ? a : [...a, [v.replace(/^--/, ''), all[i + 1]]]), []));
const base = `http://127.0.0.1:${args.port}/`;
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
let failed = 0;
const tStart = Date.now();
function check(ok, what, detail) {
  console.log(`${((Date.now() - tStart) / 1000).toFixed(1).padStart(5)} s ${ok ? 'ok  ' : 'FAIL'} ${what}${detail ? ': ' + detail : ''}`);
  if (!ok) failed++;
  return ok;
}
async function waitFor(page, fn, arg, timeoutMs, what) {
  try {
    await page.waitForFunction(fn, { timeout: timeoutMs, polling: 50 }, arg);
    return true;
  } catch (e) {
    check(false, what, 'timed out after ' + timeoutMs + ' ms');
    return false;
  }
}
// A DOM click (the element's own click()): the page updates at the display rate, so a mouse
// click at coordinates measured a moment earlier may miss a button that moved.
const click = (page, sel) => page.$eval(sel, (b) => b.click());
const frame = (page) => page.evaluate(() => {
  const f = window.deckhandStation.state.frame;
  return f ? { t: f.vs.stamp.sim_time_s, claw_x: f.vs.claw_x_m, claw_y: f.vs.claw_y_m, mu: f.vs.wheels.map((w) => w.mu),
    cvx: f.rsd ? f.rsd.carriage_vx_mps : NaN, cvy: f.rsd ? f.rsd.carriage_vy_mps : NaN, control: f.control,
    health: f.health } : null;
});

const browser = await puppeteer.launch({
  executablePath: args.chromium,
  headless: true,
  args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage', '--no-first-run', '--disable-extensions',
    '--disable-background-timer-throttling', '--disable-renderer-backgrounding', '--disable-backgrounding-occluded-windows'],
  defaultViewport: { width: 1150, height: 1000 },
});
const consoleErrors = [];
try {
  const page = await browser.newPage();
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warn') consoleErrors.push(m.type() + ': ' + m.text()); });
  page.on('pageerror', (e) => consoleErrors.push('page error: ' + e.message));
  page.on('requestfailed', (r) => consoleErrors.push('request failed: ' + r.url()));
  const t0 = Date.now();
  await page.goto(base, { waitUntil: 'domcontentloaded', timeout: 60000 });

  // 1. live state updates
  if (await waitFor(page, () => window.deckhandStation.drawnFrames > 5 && window.deckhandStation.state.frame.vs, null, 30000, 'state frames arrive')) {
    const a = await frame(page);
    await sleep(500);
    const b = await frame(page);
    check(b.t > a.t + 0.2, 'live state updates (sim time advances)', `${a.t.toFixed(3)} -> ${b.t.toFixed(3)} s`);
    const fps = await page.evaluate(async () => { const n0 = window.deckhandStation.drawnFrames; await new Promise((r) => setTimeout(r, 1000)); return window.deckhandStation.drawnFrames - n0; });
    check(fps >= 5 && fps <= 70, 'display rate (30 Hz asked; fewer on a loaded machine)', fps + ' frames drawn per second');
    check(b.health !== null, 'Health shown', b.health ? 'frames ' + b.health.frames : 'none');
  }
  await page.screenshot({ path: path.join(args.artefacts, 'live_view.png') });

  // 2. take control; a key press moves the claw in the simulation; release holds
  await click(page, '#take');
  await waitFor(page, () => { const c = window.deckhandStation.state.frame.control; return c.holder_session === window.deckhandStation.state.session; }, null, 5000, 'control taken');
  const before = await frame(page);
  check(before.control.holder === 'trainee', 'controller shown', String(before.control.holder));
  // Conditions, not fixed sleeps: on a loaded machine the page and the core may lag.
  await page.keyboard.down('ArrowUp');
  const movedOk = await page.waitForFunction((x0) => window.deckhandStation.state.frame.vs.claw_x_m - x0 > 0.02,
    { timeout: 10000, polling: 50 }, before.claw_x).then(() => true, () => false);
  const moving = await frame(page);
  await page.screenshot({ path: path.join(args.artefacts, 'after_move.png') });
  await page.keyboard.up('ArrowUp');
  check(movedOk, 'ArrowUp moves the claw forward in the simulation',
    `claw x ${before.claw_x.toFixed(3)} -> ${moving.claw_x.toFixed(3)} m, carriage vx ${moving.cvx.toFixed(3)} m/s`);
  check(Math.abs(moving.claw_y - before.claw_y) < 0.5 * Math.abs(moving.claw_x - before.claw_x), 'ArrowUp moves the claw mainly forward (the sideways part is the carriage loop yielding to the load)',
    `dx ${(moving.claw_x - before.claw_x).toFixed(4)} m, dy ${(moving.claw_y - before.claw_y).toFixed(4)} m`);
  // Released: the command holds, then the carriage stays put.
  await waitFor(page, () => window.deckhandStation.state.frame.control.cmd.hold && Math.abs(window.deckhandStation.state.frame.rsd.carriage_vx_mps) < 0.005, null, 5000, 'release: the command holds');
  const released = await frame(page);
  await page.waitForFunction((t0) => window.deckhandStation.state.frame.vs.stamp.sim_time_s > t0 + 1.0, { timeout: 10000, polling: 50 }, released.t).catch(() => {});
  const held = await frame(page);
  check(Math.abs(held.claw_x - released.claw_x) < 0.005 && held.t > released.t + 0.9, 'releasing the key holds the carriage',
    `claw x ${released.claw_x.toFixed(4)} -> ${held.claw_x.toFixed(4)} m over ${(held.t - released.t).toFixed(2)} s of sim time`);

  // 3. emergency stop while the key is still held
  await page.keyboard.down('ArrowRight');
  const sideOk = await page.waitForFunction(() => window.deckhandStation.state.frame.rsd.carriage_vy_mps > 0.01, { timeout: 10000, polling: 50 }).then(() => true, () => false);
  const sideways = await frame(page);
  check(sideOk, 'ArrowRight drives the carriage to starboard', `vy ${sideways.cvy.toFixed(3)} m/s`);
  await click(page, '#estop');
  await waitFor(page, () => window.deckhandStation.state.frame.control.estop && Math.hypot(window.deckhandStation.state.frame.rsd.carriage_vx_mps, window.deckhandStation.state.frame.rsd.carriage_vy_mps) < 0.005, null, 5000, 'e-stop: the carriage stops');
  const stopped1 = await frame(page);
  await page.waitForFunction((t0) => window.deckhandStation.state.frame.vs.stamp.sim_time_s > t0 + 0.5, { timeout: 10000, polling: 50 }, stopped1.t).catch(() => {});
  const stopped2 = await frame(page);
  const keyStillHeld = await page.evaluate(() => window.deckhandStation.state.keys.has('ArrowRight'));
  await page.keyboard.up('ArrowRight');
  check(keyStillHeld && stopped2.control.estop && Math.hypot(stopped2.cvx, stopped2.cvy) < 0.005 && Math.abs(stopped2.claw_y - stopped1.claw_y) < 0.005,
    'emergency stop stops the carriage (key still held)',
    `|v| ${Math.hypot(stopped2.cvx, stopped2.cvy).toFixed(4)} m/s, claw y ${stopped1.claw_y.toFixed(4)} -> ${stopped2.claw_y.toFixed(4)} m over ${(stopped2.t - stopped1.t).toFixed(2)} s`);
  await click(page, '#estop-clear');
  await waitFor(page, () => !window.deckhandStation.state.frame.control.estop, null, 2000, 'emergency stop cleared');

  // 4. a bad command from the browser is refused with a clear error (and changes nothing)
  const f0 = await frame(page);
  const x0 = f0.claw_x;
  await page.evaluate(() => window.deckhandStation.state.ws.send(JSON.stringify({ type: 'drive', vx_mps: 99, vy_mps: 0 })));
  await waitFor(page, () => [...document.querySelectorAll('#log li.error')].some((li) => li.textContent.includes("'vx_mps' = 99 is outside")), null, 2000, 'bad command refused with a clear error');
  await sleep(700);  // Health comes every 0.25 s
  const f1 = await frame(page);
  check(Math.abs(f1.claw_x - x0) < 0.005, 'the refused command did not move the claw');
  check(f1.health.rejected_samples === f0.health.rejected_samples, 'the refused command never reached sim_core (its rejected-sample count is unchanged)',
    `${f0.health.rejected_samples} -> ${f1.health.rejected_samples}`);

  // 5. instructor: wet deck -> the simulation reports the new deck mu
  const dry = (await frame(page)).mu;
  await click(page, '#wet');
  const wetOk = await waitFor(page, () => window.deckhandStation.state.frame.vs.wheels.every((w) => Math.abs(w.mu - 0.3) < 1e-9), null, 3000, 'wet deck reaches the simulation');
  if (wetOk) check(true, 'wet deck changes the deck mu sim_core reports', `mu ${dry.map((m) => m.toFixed(2))} -> 0.30`);
  await sleep(300);
  await page.screenshot({ path: path.join(args.artefacts, 'wet_deck.png') });

  // 6. mark and end the run: the score is shown and saved
  await click(page, '#mark');
  await click(page, '#endrun');
  if (await waitFor(page, () => document.querySelector('#score').textContent.includes('ENDED'), null, 3000, 'score shown at the end of the run')) {
    const saved = await page.evaluate(() => window.deckhandStation.state.lastScore);
    check(saved && saved.saved_to && fs.existsSync(saved.saved_to), 'score saved as JSON', saved && saved.saved_to);
    if (saved && saved.saved_to) {
      const j = JSON.parse(fs.readFileSync(saved.saved_to, 'utf8'));
      check(j.peak_probe_force_N > 0 && j.limits.length === 3 && j.marks.length === 1, 'saved score has peak, limits and the mark',
        `peak ${j.peak_probe_force_N.toFixed(0)} N, marks ${j.marks.length}`);
    }
  }
  await page.screenshot({ path: path.join(args.artefacts, 'score.png') });
  await click(page, '#release');

  // 7. a station that requires its token: watching works, commands without it are refused
  const p2 = await browser.newPage();
  p2.on('pageerror', (e) => consoleErrors.push('page error (token page): ' + e.message));
  await p2.goto(`http://127.0.0.1:${args['token-port']}/`, { waitUntil: 'domcontentloaded', timeout: 60000 });
  await waitFor(p2, () => window.deckhandStation.state.hello && window.deckhandStation.drawnFrames > 2, null, 20000, 'token station shows the state');
  await click(p2, '#start');
  await sleep(500);
  console.log('token page log: ' + await p2.evaluate(() => [...document.querySelectorAll('#log li')].map((li) => li.textContent).join(' | ')));
  await waitFor(p2, () => [...document.querySelectorAll('#log li.error')].some((li) => li.textContent.includes('command refused') && li.textContent.includes('token')), null, 3000, 'command without the token refused');
  check((await p2.evaluate(() => window.deckhandStation.state.authorized)) === false, 'session without the token is not authorized');
  await p2.close();

  check(consoleErrors.length === 0, 'no console errors or warnings', consoleErrors.join(' | '));
  console.log(`browser test took ${((Date.now() - t0) / 1000).toFixed(1)} s`);
} catch (e) {
  check(false, 'browser test ran', e.stack);
} finally {
  await browser.close();
}
process.exit(failed ? 1 : 0);
