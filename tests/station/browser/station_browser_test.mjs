// Drives Debian's chromium headless (puppeteer-core) through the station page against a live
// simulation (started by station_browser_test.cpp). Exits 0 when every check passed; prints
// one line per check. Screenshots into --artefacts.
//   node station_browser_test.mjs --port P --token T --chromium PATH --artefacts DIR --scores DIR
//        --recording NAME (a recording of --recordings-dir the page replays)
import fs from 'node:fs';
import path from 'node:path';
import puppeteer from 'puppeteer-core';

const args = Object.fromEntries(process.argv.slice(2).reduce((a, v, i, all) => (i % 2 ? a : [...a, [v.replace(/^--/, ''), all[i + 1]]]), []));
const base = `http://127.0.0.1:${args.port}/`;
const withToken = `${base}?token=${args.token}`;
// Every wait is on a condition, with a generous timeout: the suite runs on a 2-core machine at
// a load of 10+ where chromium, the station and sim_core may each stall for seconds. A passing
// run never waits for a timeout.
const T = 60000;
const kCreepMax_mps = 0.003;  // the held carriage's brake creep under a probe load up to 30 kN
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
// A new page at url. On a loaded machine chromium may swap a new page's frame under puppeteer
// ("detached Frame"): then once more with a fresh page.
async function openPage(url, setup) {
  for (let attempt = 1; ; attempt++) {
    const p = await browser.newPage();
    if (setup) setup(p);
    try {
      await p.goto(url, { waitUntil: 'domcontentloaded', timeout: 60000 });
      return p;
    } catch (e) {
      if (attempt >= 3) throw e;
      console.log(`opening ${url} failed (${e.message}); again`);
      await p.close().catch(() => {});
    }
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
  timeout: 120000,          // chromium's start took 30 s at load 30 (puppeteer's default: 30 s)
  protocolTimeout: 240000,
});
console.log(`chromium started in ${((Date.now() - tStart) / 1000).toFixed(1)} s`);
const consoleErrors = [];
try {
  const t0 = Date.now();
  const page = await openPage(withToken, (p) => {
    p.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warn') consoleErrors.push(m.type() + ': ' + m.text()); });
    p.on('pageerror', (e) => consoleErrors.push('page error: ' + e.message));
    p.on('requestfailed', (r) => consoleErrors.push('request failed: ' + r.url()));
  });
  console.log(`page loaded in ${((Date.now() - t0) / 1000).toFixed(1)} s`);

  // 1. live state updates
  if (await waitFor(page, () => window.deckhandStation.drawnFrames > 5 && window.deckhandStation.state.frame.vs, null, 30000, 'state frames arrive')) {
    const a = await frame(page);
    await page.waitForFunction((t0) => window.deckhandStation.state.frame.vs.stamp.sim_time_s > t0 + 0.2, { timeout: T, polling: 50 }, a.t).catch(() => {});
    const b = await frame(page);
    check(b.t > a.t + 0.2, 'live state updates (sim time advances)', `${a.t.toFixed(3)} -> ${b.t.toFixed(3)} s`);
    // Drawing: each new state is drawn once, on an animation frame (headless chromium does not
    // tie animation frames to a display, so a frames-per-second bound would mean nothing here;
    // what matters is that the page keeps drawing new states and never draws more often than
    // states arrive or than animation frames come).
    const c0 = await page.evaluate(() => ({ ...window.deckhandStation, state: undefined, history: undefined }));
    await page.waitForFunction((n0) => window.deckhandStation.drawnFrames >= n0 + 10, { timeout: T, polling: 50 }, c0.drawnFrames).catch(() => {});
    const c1 = await page.evaluate(() => ({ ...window.deckhandStation, state: undefined, history: undefined }));
    const drawn = c1.drawnFrames - c0.drawnFrames, got = c1.statesReceived - c0.statesReceived, raf = c1.animationFrames - c0.animationFrames;
    check(drawn >= 10 && drawn <= got + 1 && drawn <= raf, 'the page keeps drawing the live state, each new state at most once per animation frame',
      `${drawn} drawn, ${got} states received, ${raf} animation frames`);
    check(b.health !== null, 'Health shown', b.health ? 'frames ' + b.health.frames : 'none');
  }
  await page.screenshot({ path: path.join(args.artefacts, 'live_view.png') });

  // 2. take control; a key press moves the claw in the simulation; release holds
  await click(page, '#take');
  await waitFor(page, () => { const c = window.deckhandStation.state.frame.control; return c.holder_session === window.deckhandStation.state.session; }, null, T, 'control taken');
  const before = await frame(page);
  check(before.control.holder === 'trainee', 'controller shown', String(before.control.holder));
  // Conditions, not fixed sleeps: on a loaded machine the page and the core may lag.
  await page.keyboard.down('ArrowUp');
  const movedOk = await page.waitForFunction((x0) => window.deckhandStation.state.frame.vs.claw_x_m - x0 > 0.02,
    { timeout: T, polling: 50 }, before.claw_x).then(() => true, () => false);
  const moving = await frame(page);
  await page.screenshot({ path: path.join(args.artefacts, 'after_move.png') });
  await page.keyboard.up('ArrowUp');
  check(movedOk, 'ArrowUp moves the claw forward in the simulation',
    `claw x ${before.claw_x.toFixed(3)} -> ${moving.claw_x.toFixed(3)} m, carriage vx ${moving.cvx.toFixed(3)} m/s`);
  check(Math.abs(moving.claw_y - before.claw_y) < 0.5 * Math.abs(moving.claw_x - before.claw_x), 'ArrowUp moves the claw mainly forward (the sideways part is the carriage loop yielding to the load)',
    `dx ${(moving.claw_x - before.claw_x).toFixed(4)} m, dy ${(moving.claw_y - before.claw_y).toFixed(4)} m`);
  // Released: the command holds, then the carriage stays put.
  await waitFor(page, () => window.deckhandStation.state.frame.control.cmd.hold && Math.abs(window.deckhandStation.state.frame.rsd.carriage_vx_mps) < 0.005, null, T, 'release: the command holds');
  const released = await frame(page);
  await page.waitForFunction((t0) => window.deckhandStation.state.frame.vs.stamp.sim_time_s > t0 + 1.0, { timeout: T, polling: 50 }, released.t).catch(() => {});
  const held = await frame(page);
  // Held, the carriage brake is viscous (1e7 N s/m: 1 mm/s of creep per 10 kN of probe load,
  // data/vehicles): over however long a loaded machine takes, the claw creeps at most a few mm/s,
  // against the 60 mm/s it was driven at.
  const creep = (a, b, key) => Math.abs(b[key] - a[key]) / Math.max(b.t - a.t, 1e-9);
  check(creep(released, held, 'claw_x') < kCreepMax_mps && held.t > released.t + 0.9, 'releasing the key holds the carriage',
    `claw x ${released.claw_x.toFixed(4)} -> ${held.claw_x.toFixed(4)} m over ${(held.t - released.t).toFixed(2)} s of sim time`);

  // 3. emergency stop while the key is still held
  await page.keyboard.down('ArrowRight');
  const sideOk = await page.waitForFunction(() => window.deckhandStation.state.frame.rsd.carriage_vy_mps > 0.01, { timeout: T, polling: 50 }).then(() => true, () => false);
  const sideways = await frame(page);
  check(sideOk, 'ArrowRight drives the carriage to starboard', `vy ${sideways.cvy.toFixed(3)} m/s`);
  await click(page, '#estop');
  await waitFor(page, () => window.deckhandStation.state.frame.control.estop && Math.hypot(window.deckhandStation.state.frame.rsd.carriage_vx_mps, window.deckhandStation.state.frame.rsd.carriage_vy_mps) < 0.005, null, T, 'e-stop: the carriage stops');
  const stopped1 = await frame(page);
  await page.waitForFunction((t0) => window.deckhandStation.state.frame.vs.stamp.sim_time_s > t0 + 0.5, { timeout: T, polling: 50 }, stopped1.t).catch(() => {});
  const stopped2 = await frame(page);
  const keyStillHeld = await page.evaluate(() => window.deckhandStation.state.keys.has('ArrowRight'));
  await page.keyboard.up('ArrowRight');
  check(keyStillHeld && stopped2.control.estop && Math.hypot(stopped2.cvx, stopped2.cvy) < 0.005 && creep(stopped1, stopped2, 'claw_y') < kCreepMax_mps,
    'emergency stop stops the carriage (key still held)',
    `|v| ${Math.hypot(stopped2.cvx, stopped2.cvy).toFixed(4)} m/s, claw y ${stopped1.claw_y.toFixed(4)} -> ${stopped2.claw_y.toFixed(4)} m over ${(stopped2.t - stopped1.t).toFixed(2)} s`);
  await click(page, '#estop-clear');
  await waitFor(page, () => !window.deckhandStation.state.frame.control.estop, null, T, 'emergency stop cleared');

  // 4. a bad command from the browser is refused with a clear error (and changes nothing)
  const f0 = await frame(page);
  const x0 = f0.claw_x;
  await page.evaluate(() => window.deckhandStation.state.ws.send(JSON.stringify({ type: 'drive', vx_mps: 99, vy_mps: 0 })));
  await waitFor(page, () => [...document.querySelectorAll('#log li.error')].some((li) => li.textContent.includes("'vx_mps' = 99 is outside")), null, T, 'bad command refused with a clear error');
  // A Health sample counting frames well after the refusal (Health comes every 0.25 s).
  const stepAtRefusal = await page.evaluate(() => window.deckhandStation.state.frame.vs.stamp.step);
  await waitFor(page, (k) => window.deckhandStation.state.frame.health.frames > k + 300, stepAtRefusal, T, 'a Health sample after the refusal');
  const f1 = await frame(page);
  check(Math.abs(f1.claw_x - x0) < 0.005, 'the refused command did not move the claw');
  check(f1.health.rejected_samples === f0.health.rejected_samples, 'the refused command never reached sim_core (its rejected-sample count is unchanged)',
    `${f0.health.rejected_samples} -> ${f1.health.rejected_samples}`);

  // 5. instructor: wet deck -> the simulation reports the new deck mu
  const dry = (await frame(page)).mu;
  await click(page, '#wet');
  const wetOk = await waitFor(page, () => window.deckhandStation.state.frame.vs.wheels.every((w) => Math.abs(w.mu - 0.3) < 1e-9), null, T, 'wet deck reaches the simulation');
  if (wetOk) check(true, 'wet deck changes the deck mu sim_core reports', `mu ${dry.map((m) => m.toFixed(2))} -> 0.30`);
  await waitFor(page, () => document.querySelector('#mu').textContent === '0.30', null, T, 'wet deck drawn');
  // The tail-wheel lock lever reaches sim_core (its pin then engages near castor centre: tested
  // in sim_core's lockstep test), and off again.
  await click(page, '#taillock');
  const lockSent = await waitFor(page, () => [...document.querySelectorAll('#log li')].some((li) => li.textContent.includes('ok: sim set tail_wheel_lock 1')), null, T, 'tail-wheel lock lever sent');
  if (lockSent) check(true, 'tail-wheel lock lever reaches sim_core (SimControl tail_wheel_lock 1)');
  await click(page, '#taillock');
  await waitFor(page, () => [...document.querySelectorAll('#log li')].some((li) => li.textContent.includes('ok: sim set tail_wheel_lock 0')), null, T, 'tail-wheel lock released');
  await page.screenshot({ path: path.join(args.artefacts, 'wet_deck.png') });

  // 6. mark and end the run: the score is shown and saved
  await click(page, '#mark');
  await click(page, '#endrun');
  if (await waitFor(page, () => document.querySelector('#score').textContent.includes('ENDED'), null, T, 'score shown at the end of the run')) {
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

  // 7. replay a recording of this run in the same view: seek (paused: the drawn state jumps to
  // the first recorded state at the target), play, rate; mark and export the window around it.
  const drawnT = () => page.evaluate(() => window.deckhandStation.lastDrawn.t);
  const listed = await (async () => {
    const until = Date.now() + 60000;  // the test's recorder closes its file after --record-s
    while (Date.now() < until) {
      await click(page, '#rec-refresh');
      if (await page.waitForFunction((n) => [...document.querySelectorAll('#recordings option')].some((o) => o.value === n),
        { timeout: 1000, polling: 100 }, args.recording).then(() => true, () => false)) return true;
    }
    return false;
  })();
  check(listed, 'the recording is offered', args.recording);
  await page.select('#recordings', args.recording);
  await click(page, '#rec-open');
  if (await waitFor(page, (n) => { const f = window.deckhandStation.state.frame; return f.replay && f.replay.file === n && f.vs; }, args.recording, T, 'replay opens in the view')) {
    const r0 = await page.evaluate(() => window.deckhandStation.state.frame.replay);
    check(r0.paused && r0.t_last_s - r0.t_first_s > 3, 'replay opened paused', `t ${r0.t_first_s.toFixed(2)} … ${r0.t_last_s.toFixed(2)} s`);
    const seekTo = async (target) => {
      await page.$eval('#rp-t', (e, v) => { e.value = String(v); }, target);
      await click(page, '#rp-go');
      return page.waitForFunction((t) => { const d = window.deckhandStation.lastDrawn; return d && d.t >= t - 1e-9 && d.t < t + 0.05; },
        { timeout: T, polling: 50 }, target).then(() => true, () => false);
    };
    const fwd = r0.t_first_s + 0.7 * (r0.t_last_s - r0.t_first_s), back = r0.t_first_s + 0.2 * (r0.t_last_s - r0.t_first_s);
    const okF = await seekTo(fwd);
    check(okF, 'replay seeks forward: the drawn state jumps to the target', `target ${fwd.toFixed(3)} s, drawn ${(await drawnT()).toFixed(3)} s`);
    const okB = await seekTo(back);
    check(okB, 'replay seeks back: the drawn state jumps to the target', `target ${back.toFixed(3)} s, drawn ${(await drawnT()).toFixed(3)} s`);
    await page.screenshot({ path: path.join(args.artefacts, 'replay_view.png') });
    await click(page, '#rp-play');
    check(await page.waitForFunction((t) => window.deckhandStation.lastDrawn.t > t + 0.5, { timeout: T, polling: 50 }, back).then(() => true, () => false),
      'replay plays on from the seek', `drawn ${(await drawnT()).toFixed(3)} s`);
    await click(page, '#rp-pause');
    await waitFor(page, () => window.deckhandStation.state.frame.replay.paused, null, T, 'replay pauses');
    await page.select('#rp-rate', '4');
    await waitFor(page, () => window.deckhandStation.state.frame.replay.rate === 4, null, T, 'replay rate 4 shown');
    // Mark in the replay, export the window 1 s around it.
    check(await seekTo(back), 'replay seeks back again while paused', `drawn ${(await drawnT()).toFixed(3)} s`);
    await click(page, '#mark');
    await waitFor(page, () => window.deckhandStation.state.win.marks.length === 1, null, T, 'replay mark kept for the window');
    await page.$eval('#win-around', (e) => { e.value = '1'; });
    await click(page, '#export');
    if (await waitFor(page, () => document.querySelector('#export-result').textContent.startsWith('exported'), null, T, 'window exported')) {
      const txt = await page.$eval('#export-result', (e) => e.textContent);
      const csv = txt.split(': ')[1].split(' (+')[0];
      const lines = fs.existsSync(csv) ? fs.readFileSync(csv, 'utf8').trim().split('\n').filter((l) => !l.startsWith('#')) : [];
      const yaml = csv.replace(/\.csv$/, '.yaml');
      check(lines.length > 10 && fs.existsSync(yaml), 'export: the measurement CSV and its sidecar are written', `${csv}: ${lines.length - 1} rows`);
      fs.writeFileSync(path.join(args.artefacts, 'exported_csv.txt'), csv + '\n');
    }
    await click(page, '#live');
    await waitFor(page, () => window.deckhandStation.state.frame.replay === null, null, T, 'back to the live view');
  }

  // 8. the station requires its token: a page without it may watch, its commands are refused
  const p2 = await openPage(base,
    (p) => p.on('pageerror', (e) => consoleErrors.push('page error (token page): ' + e.message)));
  await waitFor(p2, () => window.deckhandStation.state.hello && window.deckhandStation.drawnFrames > 2, null, T, 'token station shows the state');
  await click(p2, '#start');
  const refused = await waitFor(p2, () => [...document.querySelectorAll('#log li.error')].some((li) => li.textContent.includes('command refused') && li.textContent.includes('token')), null, T, 'command without the token refused');
  if (refused) check(true, 'command without the token refused');
  else console.log('token page log: ' + await p2.evaluate(() => [...document.querySelectorAll('#log li')].map((li) => li.textContent).join(' | ')));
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
