// Deckhand station page: live deck view, traces, operator and instructor controls over the
// station's WebSocket (station/README.md, "Protocol"). Plain JavaScript, no library.
// Deck axes D: x forward (up on screen), y starboard (right on screen); heading positive nose
// to starboard (clockwise on screen); castor 0 = trailing straight aft (docs/conventions.md).
'use strict';

const $ = (id) => document.getElementById(id);
const DEG = 180 / Math.PI;

const st = {
  ws: null, session: 0, hello: null, frame: null, authorized: false,
  keys: new Set(), driving: false, tailLock: false, estop: false,
  trail: [], traces: [], lastScore: null, frames: 0,
  gamepadActive: false,
  replay: null,                            // the replay status while a recording is shown
  win: { start: null, end: null, marks: [] },  // export window in the recording's sim time
};
// For tests and the latency benchmark: the last drawn claw position and when it was drawn;
// states received, frames drawn, animation frames seen (a state is drawn at most once, on the
// next animation frame: a burst of states from a loaded network is drawn once).
window.deckhandStation = { drawnFrames: 0, statesReceived: 0, animationFrames: 0, lastDrawn: null, history: [],
  bytesReceived: 0, keyDownAt: null, state: st };

// ---------------------------------------------------------------- connection
function connect() {
  const token = new URLSearchParams(location.search).get('token');
  const url = (location.protocol === 'https:' ? 'wss://' : 'ws://') + location.host + '/ws' +
              (token ? '?token=' + encodeURIComponent(token) : '');
  const ws = new WebSocket(url);
  st.ws = ws;
  ws.onopen = () => { $('link').textContent = 'connected'; $('link').className = 'ok'; };
  ws.onclose = () => {
    $('link').textContent = 'disconnected: retrying'; $('link').className = 'bad';
    st.session = 0;
    setTimeout(connect, 1000);
  };
  ws.onmessage = (ev) => {
    window.deckhandStation.bytesReceived += ev.data.length;
    let m;
    try { m = JSON.parse(ev.data); } catch (e) { log('bad message from the station', true); return; }
    if (m.type === 'hello') onHello(m);
    else if (m.type === 'state') onState(m);
    else if (m.type === 'error') log(m.message, true);
    else if (m.type === 'ack') {
      if (m.what === 'mark') {
        if (m.replay) { st.win.marks.push(m.t_s); showWindow(); }
        log((m.replay ? 'replay ' : '') + 'marked at t = ' + m.t_s.toFixed(2) + ' s');
      } else if (m.what !== 'replay') log('ok: ' + m.what);
    }
    else if (m.type === 'event') log('sent to the simulation: ' + m.what);
    else if (m.type === 'score') onScore(m.score);
    else if (m.type === 'recordings') onRecordings(m.files);
    else if (m.type === 'exported') onExported(m);
  };
}

function send(obj) {
  if (st.ws && st.ws.readyState === WebSocket.OPEN) st.ws.send(JSON.stringify(obj));
}

function log(text, error) {
  const li = document.createElement('li');
  li.textContent = new Date().toLocaleTimeString() + '  ' + text;
  if (error) li.className = 'error';
  const ul = $('log');
  ul.insertBefore(li, ul.firstChild);
  while (ul.children.length > 60) ul.removeChild(ul.lastChild);
}

// ---------------------------------------------------------------- hello: catalogue, geometry
function onHello(h) {
  st.hello = h; st.session = h.session; st.authorized = h.authorized;
  $('scenario').textContent = h.scenario + (h.view_only ? ' (view only)' : '');
  const sel = $('scenarios');
  sel.textContent = '';
  for (const n of h.scenarios) {
    const o = document.createElement('option');
    o.value = n; o.textContent = n; if (n === h.scenario_file) o.selected = true;
    sel.appendChild(o);
  }
  const faults = $('faults');
  faults.textContent = '';
  for (const f of h.catalogue.faults) {
    if (f.name === 'clear_all' || f.name === 'sensor_probe_bias') continue;
    const label = document.createElement('label');
    const cb = document.createElement('input');
    cb.type = 'checkbox'; cb.id = 'fault-' + f.name; cb.title = f.what;
    cb.addEventListener('change', () => send({ type: 'sim', command: 'fault', argument: f.name, value: cb.checked ? 1 : 0 }));
    label.appendChild(cb); label.appendChild(document.createTextNode(' ' + f.name.replace(/_/g, ' ')));
    faults.appendChild(label);
  }
  $('mu-set').value = h.vehicle.deck_mu_dry;
  updateSliders();
  if (!h.authorized) log('this station needs its token for commands: you may watch only', true);
  if (h.view_only) log('view-only station (replay or observer)');
  $('replaypanel').style.display = h.replay_available ? '' : 'none';
  if (h.replay_available) send({ type: 'replay', action: 'list' });
}

// ---------------------------------------------------------------- state frames
// A state frame is stored at once (tests, latency probe) and drawn on the next animation frame.
// The probe peak of states not drawn is carried to the drawn one (a short peak is never lost).
let pendingState = null, pendingPeak = 0;
function onState(f) {
  st.frame = f; st.frames++;
  window.deckhandStation.statesReceived++;
  const vs = f.vs;
  if (vs) {
    const h = window.deckhandStation.history;
    h.push({ t: vs.stamp.sim_time_s, claw_x: vs.claw_x_m, claw_y: vs.claw_y_m, recv_ms: performance.now(), wall_ms: f.wall_ms,
      cvx: f.rsd ? f.rsd.carriage_vx_mps : null, cvy: f.rsd ? f.rsd.carriage_vy_mps : null, cmd: f.control ? f.control.cmd : null });
    if (h.length > 600) h.shift();
  }
  if (pendingState === null) requestAnimationFrame(onAnimationFrame);
  pendingState = f;
  pendingPeak = Math.max(pendingPeak, f.probe_peak_N || 0);
}
function onAnimationFrame() {
  window.deckhandStation.animationFrames++;
  const f = pendingState, peak = pendingPeak;
  pendingState = null; pendingPeak = 0;
  if (f) showState(f, peak);
}

function showState(f, peak) {
  const vs = f.vs;
  if (vs) {
    const t = vs.stamp.sim_time_s;
    $('simtime').textContent = 't = ' + t.toFixed(2) + ' s';
    const last = st.trail[st.trail.length - 1];
    if (last && t < last.t - 1e-9) { st.trail = []; st.traces = []; }  // reset or load
    if (!last || Math.hypot(vs.x_m - last.x, vs.y_m - last.y) > 0.02 || t < last.t) st.trail.push({ t, x: vs.x_m, y: vs.y_m });
    if (st.trail.length > 3000) st.trail.shift();
    const probe = Math.hypot(vs.probe_fx_N, vs.probe_fy_N);
    st.traces.push({ t, probe: Math.max(probe, peak), heading: vs.heading_rad * DEG, castor: vs.castor_rad * DEG });
    while (st.traces.length && st.traces[0].t < t - 20) st.traces.shift();
    $('roll').textContent = (vs.deck_roll_rad * DEG).toFixed(2);
    $('pitch').textContent = (vs.deck_pitch_rad * DEG).toFixed(2);
    $('mu').textContent = vs.wheels[0].mu.toFixed(2);
    $('castor').textContent = (vs.castor_rad * DEG).toFixed(1);
    $('heading').textContent = (vs.heading_rad * DEG).toFixed(2);
  }
  showReplay(f.replay);
  showHealth(f.health, vs, f.vs_age_s);
  showControl(f.control);
  showLiveScore(f.run);
  draw();
}

function showHealth(h, vs, age) {
  const el = $('health');
  if (age !== null && age > 1.0) {
    el.textContent = 'NO DATA: no VehicleState from sim_core for ' + age.toFixed(0) + ' s (simulation ended or lost)';
    el.className = 'health degraded'; return;
  }
  if (!h) { el.textContent = 'Health: no Health from sim_core yet'; el.className = 'health degraded'; return; }
  const names = h.degraded_names.length ? 'DEGRADED: ' + h.degraded_names.join(', ') : 'ok';
  el.textContent = 'Health ' + names + ' · frames ' + h.frames + ' · deadline misses ' + h.deadline_misses +
    ' · tire misses ' + h.tire_misses + ' · rejected ' + h.rejected_samples +
    ' · lateness p99 ' + (h.lateness_p99_s * 1e6).toFixed(0) + ' µs' + (vs && vs.degraded ? ' · frame degraded' : '');
  el.className = 'health' + (h.degraded ? ' degraded' : '');
}

function showControl(c) {
  if (!c) return;
  const you = c.holder_session !== 0 && c.holder_session === st.session;
  st.driving = you;
  let who = c.holder === null ? 'nobody at this station' : c.holder + (you ? ' (you)' : '');
  $('holder').textContent = who;
  $('holder').className = you ? 'you' : '';
  // Exclusive ownership of RsdCommand: the station's commands replace rsd_controller's while
  // it commands; the owner is what the station's own reader (sim_core's QoS) receives.
  const o = c.carriage_owner;
  $('owner').textContent = o ? o.source + (o.this_station ? ' (this station)' : '') : 'nobody (no RsdCommand)';
  $('owner').className = o && o.this_station ? 'you' : '';
  st.estop = c.estop;
  $('estop').classList.toggle('on', c.estop);
  $('estop').textContent = c.estop ? 'STOPPED (latched)' : 'EMERGENCY STOP';
  $('take').disabled = you; $('release').disabled = !you;
  const cmd = c.cmd;
  $('cmd').textContent = 'command: ' + (c.station_commanding ? (cmd.hold ? 'HOLD' : 'vx ' + cmd.vx_mps.toFixed(2) + ' vy ' + cmd.vy_mps.toFixed(2) + ' m/s') : 'not commanding') +
    (c.estop ? ' · EMERGENCY STOP' : '') + (c.deadman_tripped ? ' · dead-man hold' : '') + (lockText());
  const conds = Object.entries(c.conditions).map(([k, v]) => k + ' = ' + v);
  $('conditions').textContent = 'conditions set: ' + (conds.length ? conds.join(', ') : 'none');
  if (st.hello) for (const f of st.hello.catalogue.faults) {
    const cb = $('fault-' + f.name);
    if (cb && document.activeElement !== cb) cb.checked = f.name in c.conditions;
  }
}

// The pin holds the castor still relative to the body (castor rate exactly 0) once it engaged.
function lockText() {
  if (!$('taillock').checked) return '';
  const vs = st.frame && st.frame.vs;
  return vs && vs.castor_rate_radps === 0 && Math.abs(vs.castor_rad * DEG) <= 10 ? ' · tail-wheel LOCKED' : ' · tail-wheel lock pulled (engages near centre)';
}

function scoreTable(s) {
  const rows = [
    ['time to straighten', s.time_to_straighten_s === null ? 'not yet' : s.time_to_straighten_s.toFixed(2) + ' s'],
    ['peak probe force', (s.peak_probe_force_N / 1000).toFixed(1) + ' kN at ' + s.peak_probe_force_at_s.toFixed(1) + ' s'],
  ];
  for (const l of s.limits) rows.push([l.name.replace(/_/g, ' ') + ' > ' + l.limit + ' ' + l.unit,
    l.exceedances + '× (' + l.time_over_s.toFixed(2) + ' s), worst ' + l.worst.toFixed(l.unit === 'N' ? 0 : 2)]);
  rows.push(['marks', s.marks.length ? s.marks.map((m) => m.label + '@' + m.t_s.toFixed(1)).join(', ') : 'none']);
  const table = document.createElement('table');
  for (const [k, v] of rows) {
    const tr = document.createElement('tr');
    const a = document.createElement('td'); a.textContent = k;
    const b = document.createElement('td'); b.textContent = v;
    tr.appendChild(a); tr.appendChild(b); table.appendChild(tr);
  }
  return table;
}

function showLiveScore(run) {
  if (st.lastScore && (!run || run.start_s <= st.lastScore.end_s)) return;  // keep the final score shown
  st.lastScore = null;
  const el = $('score');
  el.textContent = '';
  if (!run) { el.textContent = 'no run (reset or load to start one)'; return; }
  const h = document.createElement('div'); h.textContent = 'live · ' + run.scenario + ' · ' + run.duration_s.toFixed(1) + ' s';
  el.appendChild(h); el.appendChild(scoreTable(run));
}

function onScore(s) {
  st.lastScore = s;
  const el = $('score');
  el.textContent = '';
  const h = document.createElement('div');
  h.textContent = 'RUN ' + s.run + ' ENDED (' + s.ended_by + ') · ' + s.scenario + ' · ' + s.duration_s.toFixed(1) + ' s · limits exceeded ' + s.limits_exceeded;
  el.appendChild(h); el.appendChild(scoreTable(s));
  const p = document.createElement('div'); p.className = 'hint';
  p.textContent = s.saved_to ? 'saved: ' + s.saved_to : (s.save_error || '');
  el.appendChild(p);
  log('run ' + s.run + ' scored' + (s.saved_to ? ', saved to ' + s.saved_to : ''));
}

// ---------------------------------------------------------------- replay and export
function onRecordings(files) {
  const sel = $('recordings'), was = sel.value;
  sel.textContent = '';
  for (const n of files) { const o = document.createElement('option'); o.value = n; o.textContent = n; if (n === was) o.selected = true; sel.appendChild(o); }
}
function showReplay(r) {
  const was = st.replay;
  st.replay = r || null;
  document.body.classList.toggle('replaying', !!r);
  if (!r) { $('rp-status').textContent = 'live view (no recording open)'; if (was) { st.win = { start: null, end: null, marks: [] }; showWindow(); } return; }
  if (!was || was.file !== r.file) { st.win = { start: null, end: null, marks: [] }; showWindow(); }
  const seek = $('rp-seek');
  seek.min = r.t_first_s; seek.max = r.t_last_s;
  if (document.activeElement !== seek) seek.value = r.t_s;
  $('rp-status').textContent = 'REPLAY ' + r.file + ' · t ' + r.t_s.toFixed(2) + ' s of ' + r.t_first_s.toFixed(1) + ' … ' +
    r.t_last_s.toFixed(1) + ' s · ' + (r.ended ? 'ended' : r.paused ? 'paused' : 'playing') + ' · rate ' + r.rate;
}
// The export window: start/end marked explicitly, else the marks made in the replay +- around.
function exportWindow() {
  const w = st.win, around = parseFloat($('win-around').value) || 5;
  let a = w.start, b = w.end;
  if (w.marks.length) {
    if (a === null) a = Math.min(...w.marks) - around;
    if (b === null) b = Math.max(...w.marks) + around;
  }
  if (a === null || b === null) return null;
  if (st.replay) { a = Math.max(a, st.replay.t_first_s); b = Math.min(b, st.replay.t_last_s); }
  return b > a ? [a, b] : null;
}
function showWindow() {
  const w = exportWindow();
  $('win-show').textContent = 'window: ' + (w ? w[0].toFixed(2) + ' … ' + w[1].toFixed(2) + ' s' : '-') +
    (st.win.marks.length ? ' · marks ' + st.win.marks.map((t) => t.toFixed(1)).join(', ') : '');
}
function onExported(m) {
  $('export-result').textContent = 'exported ' + m.rows + ' rows: ' + m.csv + ' (+ ' + m.sidecar.split('/').pop() + ')';
  log('exported ' + m.from_s.toFixed(2) + ' … ' + m.to_s.toFixed(2) + ' s to ' + m.csv);
}

// ---------------------------------------------------------------- drawing: deck view
const view = { cx: -3.0, cy: 0.0, scale: 24 };  // deck point (cx, cy) at the canvas centre; px per m

function toScreen(c, x, y) { return [c.width / 2 + (y - view.cy) * view.scale, c.height / 2 - (x - view.cx) * view.scale]; }
// Body point (bx, by) -> deck, for the CG at (x, y) with heading psi.
function bodyToDeck(vs, bx, by) {
  const c = Math.cos(vs.heading_rad), s = Math.sin(vs.heading_rad);
  return [vs.x_m + bx * c - by * s, vs.y_m + bx * s + by * c];
}
function path(ctx, c, pts) {
  ctx.beginPath();
  pts.forEach(([x, y], i) => { const [px, py] = toScreen(c, x, y); if (i) ctx.lineTo(px, py); else ctx.moveTo(px, py); });
}
function arrow(ctx, c, x, y, dx, dy, color) {
  const [x0, y0] = toScreen(c, x, y), [x1, y1] = toScreen(c, x + dx, y + dy);
  const len = Math.hypot(x1 - x0, y1 - y0);
  if (len < 2) return;
  ctx.strokeStyle = color; ctx.fillStyle = color; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(x0, y0); ctx.lineTo(x1, y1); ctx.stroke();
  const a = Math.atan2(y1 - y0, x1 - x0), h = Math.min(9, len / 2);
  ctx.beginPath(); ctx.moveTo(x1, y1);
  ctx.lineTo(x1 - h * Math.cos(a - 0.4), y1 - h * Math.sin(a - 0.4));
  ctx.lineTo(x1 - h * Math.cos(a + 0.4), y1 - h * Math.sin(a + 0.4)); ctx.fill();
}
// A wheel: rectangle length l, width w at deck point (x, y) with heading a.
function wheel(ctx, c, x, y, a, l, w) {
  const ca = Math.cos(a), sa = Math.sin(a);
  const pts = [[l / 2, w / 2], [l / 2, -w / 2], [-l / 2, -w / 2], [-l / 2, w / 2]].map(([u, v]) => [x + u * ca - v * sa, y + u * sa + v * ca]);
  path(ctx, c, pts); ctx.closePath(); ctx.fillStyle = '#111'; ctx.fill(); ctx.strokeStyle = '#ccc'; ctx.lineWidth = 1; ctx.stroke();
}

// Stylised Seahawk outline (folded), body axes from the CG, m.
const OUTLINE = [[5.3, 0], [5.0, 0.6], [4.2, 1.1], [3.6, 1.2], [-3.4, 1.2], [-5.5, 0.45], [-10.0, 0.35], [-10.3, 0],
  [-10.0, -0.35], [-5.5, -0.45], [-3.4, -1.2], [3.6, -1.2], [4.2, -1.1], [5.0, -0.6]];
const N_PER_M = 10000;  // force arrows: 1 m per 10 kN

function draw() {
  const c = $('deck'), ctx = c.getContext('2d');
  ctx.clearRect(0, 0, c.width, c.height);
  // deck: grid every metre, labels every 5 m
  ctx.lineWidth = 1;
  for (let x = -30; x <= 20; x++) {
    ctx.strokeStyle = x % 5 === 0 ? '#3a5468' : '#243848';
    path(ctx, c, [[x, -15], [x, 15]]); ctx.stroke();
  }
  for (let y = -15; y <= 15; y++) {
    ctx.strokeStyle = y % 5 === 0 ? '#3a5468' : '#243848';
    path(ctx, c, [[-30, y], [20, y]]); ctx.stroke();
  }
  ctx.fillStyle = '#6d8aa0'; ctx.font = '11px sans-serif';
  for (let x = -25; x <= 15; x += 5) { const [px, py] = toScreen(c, x, 0); ctx.fillText('x ' + x + ' m', 4, py - 2); void px; }
  // hangar (aft) and the RSD track along the centreline
  ctx.fillStyle = '#2b2b3b'; path(ctx, c, [[-14, -7], [-14, 7], [-30, 7], [-30, -7]]); ctx.closePath(); ctx.fill();
  ctx.fillStyle = '#99a'; { const [px, py] = toScreen(c, -15, -1.2); ctx.fillText('HANGAR', px, py); }
  ctx.strokeStyle = '#7a6a3a'; ctx.lineWidth = 2;
  path(ctx, c, [[6, -0.6], [-14, -0.6]]); ctx.stroke(); path(ctx, c, [[6, 0.6], [-14, 0.6]]); ctx.stroke();
  // scale bar
  ctx.strokeStyle = '#fff'; ctx.lineWidth = 2;
  ctx.beginPath(); ctx.moveTo(c.width - 20 - 5 * view.scale, c.height - 14); ctx.lineTo(c.width - 20, c.height - 14); ctx.stroke();
  ctx.fillStyle = '#fff'; ctx.fillText('5 m', c.width - 20 - 3 * view.scale, c.height - 18);
  ctx.fillText('↑ deck x (forward)   → y (starboard)', 8, c.height - 8);

  const f = st.frame, h = st.hello;
  if (!f || !f.vs || !h) return;
  const vs = f.vs, g = h.vehicle;
  // track behind: the CG's path
  if (st.trail.length > 1) {
    ctx.strokeStyle = '#4fa3d8'; ctx.lineWidth = 1.5; ctx.setLineDash([4, 3]);
    path(ctx, c, st.trail.map((p) => [p.x, p.y])); ctx.stroke(); ctx.setLineDash([]);
  }
  // helicopter outline
  path(ctx, c, OUTLINE.map(([bx, by]) => bodyToDeck(vs, bx, by))); ctx.closePath();
  ctx.fillStyle = 'rgba(120,140,110,0.35)'; ctx.fill(); ctx.strokeStyle = '#c8d8b0'; ctx.lineWidth = 1.5; ctx.stroke();
  // wheels and their force arrows (TireForces: ground on tire, W axes)
  const wheelsDeck = [
    { p: bodyToDeck(vs, g.main_wheel_x_m, g.main_wheel_left_y_m), a: vs.heading_rad, l: 0.9, w: 0.3 },
    { p: bodyToDeck(vs, g.main_wheel_x_m, g.main_wheel_right_y_m), a: vs.heading_rad, l: 0.9, w: 0.3 },
  ];
  const pivot = bodyToDeck(vs, g.tail_pivot_x_m, 0);
  const cc = Math.cos(vs.castor_rad), sc = Math.sin(vs.castor_rad);
  const tail = bodyToDeck(vs, g.tail_pivot_x_m - g.castor_trail_m * cc, -g.castor_trail_m * sc);
  wheelsDeck.push({ p: tail, a: vs.heading_rad + vs.castor_rad, l: 0.55, w: 0.2 });
  ctx.strokeStyle = '#ddd'; ctx.lineWidth = 2; path(ctx, c, [pivot, tail]); ctx.stroke();
  wheelsDeck.forEach((wd, i) => {
    wheel(ctx, c, wd.p[0], wd.p[1], wd.a, wd.l, wd.w);
    if (f.tires && f.tires.wheels[i]) {
      const fw = f.tires.wheels[i], ca = Math.cos(wd.a), sa = Math.sin(wd.a);
      arrow(ctx, c, wd.p[0], wd.p[1], (fw.fx_N * ca - fw.fy_N * sa) / N_PER_M, (fw.fx_N * sa + fw.fy_N * ca) / N_PER_M, '#ff9f40');
    }
  });
  ctx.fillStyle = '#fff';
  { const [px, py] = toScreen(c, tail[0], tail[1]); ctx.fillText('castor ' + (vs.castor_rad * DEG).toFixed(1) + '°', px + 10, py + 4); }
  // RSD carriage on the track and the claw on the probe
  const rsd = f.rsd;
  const kx = rsd ? rsd.carriage_x_m : vs.claw_x_m, ky = rsd ? rsd.carriage_y_m : vs.claw_y_m;
  ctx.fillStyle = 'rgba(230,190,60,0.45)'; ctx.strokeStyle = '#e6be3c'; ctx.lineWidth = 2;
  path(ctx, c, [[kx + 0.6, ky - 0.5], [kx + 0.6, ky + 0.5], [kx - 0.6, ky + 0.5], [kx - 0.6, ky - 0.5]]); ctx.closePath(); ctx.fill(); ctx.stroke();
  const [cx, cy] = toScreen(c, vs.claw_x_m, vs.claw_y_m);
  ctx.fillStyle = '#ffdd33'; ctx.beginPath(); ctx.arc(cx, cy, 5, 0, 2 * Math.PI); ctx.fill();
  const probe = bodyToDeck(vs, g.probe_x_m, 0);
  { const [px, py] = toScreen(c, probe[0], probe[1]); ctx.strokeStyle = '#f33'; ctx.lineWidth = 1.5; ctx.beginPath(); ctx.arc(px, py, 3, 0, 2 * Math.PI); ctx.stroke(); }
  // claw force on the helicopter (B axes -> D)
  const chh = Math.cos(vs.heading_rad), shh = Math.sin(vs.heading_rad);
  arrow(ctx, c, probe[0], probe[1], (vs.probe_fx_N * chh - vs.probe_fy_N * shh) / N_PER_M,
        (vs.probe_fx_N * shh + vs.probe_fy_N * chh) / N_PER_M, '#ff4040');
  // commanded carriage velocity (10 m per m/s)
  const ctl = f.control;
  if (ctl && ctl.station_commanding && !ctl.cmd.hold) arrow(ctx, c, kx, ky, ctl.cmd.vx_mps * 10, ctl.cmd.vy_mps * 10, '#40ff80');
  // deck attitude gauge (top right): roll tilts the bar, pitch moves it
  const gx = c.width - 70, gy = 60, r = 40;
  ctx.strokeStyle = '#889'; ctx.lineWidth = 1; ctx.beginPath(); ctx.arc(gx, gy, r, 0, 2 * Math.PI); ctx.stroke();
  const roll = vs.deck_roll_rad, pitch = vs.deck_pitch_rad * DEG * 4;
  ctx.strokeStyle = '#5cf'; ctx.lineWidth = 3; ctx.beginPath();
  ctx.moveTo(gx - r * Math.cos(roll), gy + pitch - r * Math.sin(roll)); ctx.lineTo(gx + r * Math.cos(roll), gy + pitch + r * Math.sin(roll)); ctx.stroke();
  ctx.fillStyle = '#ccd'; ctx.fillText('deck roll/pitch', gx - 38, gy + r + 14);
  if (st.replay) { ctx.fillStyle = '#40c0ff'; ctx.font = 'bold 18px sans-serif'; ctx.fillText('REPLAY ' + st.replay.file + '  t = ' + vs.stamp.sim_time_s.toFixed(2) + ' s', 16, c.height - 30); ctx.font = '11px sans-serif'; }
  if (ctl && ctl.estop) { ctx.fillStyle = '#ff3030'; ctx.font = 'bold 22px sans-serif'; ctx.fillText('EMERGENCY STOP', 16, 30); ctx.font = '11px sans-serif'; }
  if (f.health && f.health.degraded) { ctx.fillStyle = '#ff6060'; ctx.font = 'bold 14px sans-serif'; ctx.fillText('DEGRADED: ' + f.health.degraded_names.join(', '), 16, 52); ctx.font = '11px sans-serif'; }
  window.deckhandStation.drawnFrames++;
  window.deckhandStation.lastDrawn = { t: vs.stamp.sim_time_s, claw_x_m: vs.claw_x_m, claw_y_m: vs.claw_y_m, at_ms: performance.now() };
  drawTraces();
}

// ---------------------------------------------------------------- traces (last 20 s)
function drawTraces() {
  const c = $('traces'), ctx = c.getContext('2d');
  ctx.clearRect(0, 0, c.width, c.height);
  const tr = st.traces;
  if (tr.length < 2) return;
  const t1 = tr[tr.length - 1].t, t0 = t1 - 20;
  const lim = st.hello ? st.hello.scoring.probe_force_limit_N / 1000 : null;
  const strips = [
    { key: 'probe', label: 'probe force kN', scale: 1 / 1000, min: 0, limit: lim, color: '#ff6060' },
    { key: 'heading', label: 'heading deg', scale: 1, color: '#60c0ff' },
    { key: 'castor', label: 'castor deg', scale: 1, color: '#ffd060' },
  ];
  const hgt = c.height / strips.length;
  strips.forEach((s, i) => {
    const top = i * hgt + 4, bottom = (i + 1) * hgt - 14;
    let lo = Infinity, hi = -Infinity;
    for (const p of tr) { const v = p[s.key] * s.scale; lo = Math.min(lo, v); hi = Math.max(hi, v); }
    if (s.min !== undefined) lo = Math.min(lo, s.min);
    if (s.limit) hi = Math.max(hi, s.limit * 1.1);
    if (hi - lo < 1) { const m = (hi + lo) / 2; lo = m - 0.5; hi = m + 0.5; }
    const X = (t) => 50 + (t - t0) / 20 * (c.width - 60), Y = (v) => bottom - (v - lo) / (hi - lo) * (bottom - top);
    ctx.strokeStyle = '#2c4458'; ctx.lineWidth = 1; ctx.strokeRect(50, top, c.width - 60, bottom - top);
    ctx.fillStyle = '#9ab'; ctx.font = '11px sans-serif';
    ctx.fillText(s.label, 54, top + 12); ctx.fillText(hi.toFixed(1), 4, top + 10); ctx.fillText(lo.toFixed(1), 4, bottom);
    if (s.limit) { ctx.strokeStyle = '#a33'; ctx.setLineDash([5, 4]); ctx.beginPath(); ctx.moveTo(50, Y(s.limit)); ctx.lineTo(c.width - 10, Y(s.limit)); ctx.stroke(); ctx.setLineDash([]); }
    ctx.strokeStyle = s.color; ctx.lineWidth = 1.5; ctx.beginPath();
    tr.forEach((p, j) => { const x = X(p.t), y = Y(p[s.key] * s.scale); if (j) ctx.lineTo(x, y); else ctx.moveTo(x, y); });
    ctx.stroke();
  });
  ctx.fillStyle = '#9ab'; ctx.fillText('t ' + t0.toFixed(0) + ' … ' + t1.toFixed(1) + ' s', 54, c.height - 2);
}

// ---------------------------------------------------------------- operator input
const KEYS = { ArrowUp: [1, 0], KeyW: [1, 0], ArrowDown: [-1, 0], KeyS: [-1, 0], ArrowRight: [0, 1], KeyD: [0, 1], ArrowLeft: [0, -1], KeyA: [0, -1] };
function speed() { return (st.hello ? st.hello.max_speed_mps : 0.3) * parseFloat($('speed').value); }
function keyVector() {
  let vx = 0, vy = 0;
  for (const k of st.keys) { const d = KEYS[k]; if (d) { vx += d[0]; vy += d[1]; } }
  return [Math.sign(vx) * speed(), Math.sign(vy) * speed()];
}
function typing(e) { return e.target && (e.target.tagName === 'INPUT' && e.target.type !== 'checkbox' && e.target.type !== 'range' || e.target.tagName === 'SELECT'); }

document.addEventListener('keydown', (e) => {
  if (typing(e)) return;
  if (e.code === 'Space') { e.preventDefault(); send({ type: 'estop', on: true }); return; }
  if (e.code === 'KeyL' && !e.repeat) { $('taillock').checked = !$('taillock').checked; tailLock(); return; }
  if (e.code === 'KeyM' && !e.repeat) { mark(); return; }
  if (KEYS[e.code]) {
    e.preventDefault();
    const was = st.keys.has(e.code); st.keys.add(e.code);
    if (!was) { window.deckhandStation.keyDownAt = performance.now(); sendDrive(); }
  }
});
document.addEventListener('keyup', (e) => { if (KEYS[e.code]) { st.keys.delete(e.code); sendDrive(); } });
window.addEventListener('blur', () => { st.keys.clear(); sendDrive(); });

// Dead-man: drive messages go out while a key or the stick is held; on release one hold.
let heldBefore = false;
function sendDrive() {
  if (!st.driving) return;
  let [vx, vy] = keyVector();
  const pad = gamepadVector();
  if (pad) { vx = pad[0]; vy = pad[1]; }
  const held = vx !== 0 || vy !== 0;
  if (held || heldBefore || !st.keys.size) send({ type: 'drive', vx_mps: vx, vy_mps: vy, tail_wheel_lock: $('taillock').checked });
  heldBefore = held;
}
function gamepadVector() {
  const pads = navigator.getGamepads ? navigator.getGamepads() : [];
  for (const p of pads) {
    if (!p) continue;
    if (p.buttons[1] && p.buttons[1].pressed) send({ type: 'estop', on: true });
    const ax = -(p.axes[1] || 0), ay = p.axes[0] || 0, dz = 0.15;
    const fx = Math.abs(ax) > dz ? ax : 0, fy = Math.abs(ay) > dz ? ay : 0;
    if (fx || fy) { st.gamepadActive = true; return [fx * speed(), fy * speed()]; }
    if (st.gamepadActive) { st.gamepadActive = false; return [0, 0]; }
  }
  return null;
}
setInterval(() => { if (st.driving && (st.keys.size || st.gamepadActive || gamepadVector())) sendDrive(); }, 33);

// The tail-wheel lock lever: sim_core engages the pin when the castor comes within its
// tolerance of centre (SimControl tail_wheel_lock); RsdCommand carries the lever too.
function tailLock() {
  const on = $('taillock').checked;
  send({ type: 'sim', command: 'set', argument: 'tail_wheel_lock', value: on ? 1 : 0 });
  if (st.driving) send({ type: 'drive', vx_mps: 0, vy_mps: 0, tail_wheel_lock: on });
}
function mark() { send({ type: 'mark', label: $('marklabel').value || 'mark' }); }
function updateSliders() {
  $('mu-val').textContent = parseFloat($('mu-set').value).toFixed(2);
  $('motion-val').textContent = parseFloat($('motion').value).toFixed(2);
  $('speedval').textContent = speed().toFixed(2) + ' m/s';
}

// ---------------------------------------------------------------- buttons
function wire() {
  $('take').addEventListener('click', () => send({ type: 'take_control', name: $('opname').value || 'operator' }));
  $('release').addEventListener('click', () => send({ type: 'release_control' }));
  $('estop').addEventListener('click', () => send({ type: 'estop', on: true }));
  $('estop-clear').addEventListener('click', () => send({ type: 'estop', on: false }));
  $('taillock').addEventListener('change', tailLock);
  for (const a of ['start', 'pause', 'reset']) $(a).addEventListener('click', () => send({ type: 'sim', command: a }));
  $('load').addEventListener('click', () => send({ type: 'sim', command: 'load', argument: $('scenarios').value }));
  $('mu-apply').addEventListener('click', () => send({ type: 'sim', command: 'set', argument: 'deck_mu', value: parseFloat($('mu-set').value) }));
  $('wet').addEventListener('click', () => { $('mu-set').value = 0.3; updateSliders(); send({ type: 'sim', command: 'set', argument: 'deck_mu', value: 0.3 }); });
  $('dry').addEventListener('click', () => {
    const mu = st.hello ? st.hello.vehicle.deck_mu_dry : 0.9;
    $('mu-set').value = mu; updateSliders(); send({ type: 'sim', command: 'set', argument: 'deck_mu', value: mu });
  });
  $('motion-apply').addEventListener('click', () => send({ type: 'sim', command: 'set', argument: 'ship_motion_scale', value: parseFloat($('motion').value) }));
  $('bias-apply').addEventListener('click', () => send({ type: 'sim', command: 'fault', argument: 'sensor_probe_bias', value: parseFloat($('bias').value) || 0 }));
  $('clear-faults').addEventListener('click', () => send({ type: 'sim', command: 'fault', argument: 'clear_all', value: 1 }));
  $('mark').addEventListener('click', mark);
  $('endrun').addEventListener('click', () => send({ type: 'end_run' }));
  $('rec-refresh').addEventListener('click', () => send({ type: 'replay', action: 'list' }));
  $('rec-open').addEventListener('click', () => { if ($('recordings').value) send({ type: 'replay', action: 'open', file: $('recordings').value }); });
  $('live').addEventListener('click', () => send({ type: 'replay', action: 'live' }));
  $('rp-play').addEventListener('click', () => send({ type: 'replay', action: 'play' }));
  $('rp-pause').addEventListener('click', () => send({ type: 'replay', action: 'pause' }));
  $('rp-rate').addEventListener('change', () => send({ type: 'replay', action: 'rate', value: parseFloat($('rp-rate').value) }));
  $('rp-seek').addEventListener('change', () => send({ type: 'replay', action: 'seek', t_s: parseFloat($('rp-seek').value) }));
  $('rp-go').addEventListener('click', () => send({ type: 'replay', action: 'seek', t_s: parseFloat($('rp-t').value) || 0 }));
  $('win-start').addEventListener('click', () => { if (st.replay) { st.win.start = st.replay.t_s; showWindow(); } });
  $('win-end').addEventListener('click', () => { if (st.replay) { st.win.end = st.replay.t_s; showWindow(); } });
  $('win-around').addEventListener('input', showWindow);
  $('export').addEventListener('click', () => {
    const w = exportWindow();
    if (!w) { log('export: mark events in the replay or set a window start and end first', true); return; }
    send({ type: 'export', from_s: w[0], to_s: w[1] });
  });
  for (const id of ['mu-set', 'motion', 'speed']) $(id).addEventListener('input', updateSliders);
  updateSliders();
}

wire();
draw();
connect();
