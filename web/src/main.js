// SPDX-License-Identifier: GPL-3.0-or-later
// The `tiltrotor report` page: header, summary and metrics, 3D replay and time plots, built from the
// run data embedded in the HTML. The page reports its own state in the DOM for tests and users:
//   <body data-report-status="loading|ok|error">, and #report-status with data-plots (plots drawn),
//   data-webgl ("rendered" after the first WebGL frame), data-webgl-colors / data-webgl-stddev (the
//   first frame read back with gl.readPixels), data-replay-time, data-replay-playing, data-errors, for a
//   vehicle with a wing data-wing ("drawn", or "missing" when the geometry records none), data-elevons-deg
//   (the elevons' drawn deflection) and data-elevons-te-drop (their trailing edges' drop below the hinge, m),
//   data-mission-legs (the legs in the mission timeline under the plots; 0 without a mission), data-modes
//   (the controller's modes drawn under them; 0 without a mode machine), and
//   a list of the errors (window.onerror and unhandled rejections, captured from the first script).
// URL hash options: #autoplay starts the replay, #speed=2 sets its speed, #t=3.5 seeks (join with &).
import './style.css';
import { loadRunData } from './data.js';
import { buildPlots } from './plots.js';
import { buildScene } from './scene.js';
import { buildTimeline } from './timeline.js';

const statusEl = () => document.getElementById('report-status');
const errors = [];

function setStatus(key, value) {
  const el = statusEl();
  if (el) el.dataset[key] = String(value);
}

function refreshOverall() {
  const s = statusEl();
  const ok = errors.length === 0 && s && s.dataset.plots > 0 && s.dataset.webgl === 'rendered';
  document.body.dataset.reportStatus = errors.length ? 'error' : ok ? 'ok' : 'loading';
  setStatus('errors', errors.length);
  const summary = document.getElementById('status-text');
  if (summary) {
    summary.textContent = errors.length ? `${errors.length} error(s)` :
      `${s.dataset.plots || 0} plots, 3D scene ${s.dataset.webgl === 'rendered' ? 'rendered' : 'not rendered yet'}`;
  }
}

function addError(message) {
  errors.push(String(message));
  const list = document.getElementById('report-errors');
  if (list) {
    const li = document.createElement('li');
    li.textContent = String(message);
    list.appendChild(li);
  }
  refreshOverall();
}

function el(tag, attrs = {}, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (k === 'class') e.className = v; else if (k === 'text') e.textContent = v; else e.setAttribute(k, v);
  }
  for (const c of children) e.append(c);
  return e;
}

const num = (v, digits = 3, unit = '') =>
  v === null || v === undefined ? '–' : typeof v !== 'number' ? String(v) :
  !Number.isFinite(v) ? '–' : `${Math.abs(v) >= 1e4 || (v !== 0 && Math.abs(v) < 1e-3) ? v.toExponential(2) : +v.toPrecision(digits)}${unit ? ' ' + unit : ''}`;

/// How the samples were chosen when not all are shown (report.cpp).
const decimation = (m) => `each column's min and max in ${m.decimation.buckets} time buckets`;

function buildHeader(run) {
  const m = run.meta || {};
  const head = document.querySelector('header.report-head');
  const title = m.scenario || m.run_dir || 'tiltrotor run';
  document.title = `${title} – tiltrotor report`;
  head.append(el('h1', { text: title }));
  if (m.description) head.append(el('p', { class: 'desc', text: m.description }));
  const chips = el('div', { class: 'chips' });
  const chip = (label, value, cls = '') => chips.append(el('span', { class: `chip ${cls}` }, el('b', { text: `${label}: ` }), String(value)));
  const t = run.cols.t;
  chip('duration', `${num(t[t.length - 1] - t[0], 4)} s`);
  chip('controller', m.controller || 'none (open loop)');
  if (m.vehicle) chip('vehicle', m.vehicle);
  if (m.status) chip('run', m.status, m.status === 'completed' ? 'ok' : 'bad');
  if (run.metrics) chip('closed loop', run.metrics.stable ? 'stable' : 'NOT stable', run.metrics.stable ? 'ok' : 'bad');
  if (m.integrator) chip('integrator', m.integrator);
  chip('samples', m.samples && m.samples !== run.n ? `${run.n} shown of ${m.samples} (${decimation(m)})` : run.n);
  head.append(chips);
}

function buildSummary(container, run) {
  const m = run.meta || {};
  const rows = [];
  const section = (name) => rows.push(el('tr', { class: 'section' }, el('td', { colspan: '2', text: name })));
  const row = (name, value, cls) => rows.push(el('tr', {}, el('td', { text: name }), el('td', { class: `v ${cls || ''}`, text: value })));
  if (run.metrics) {
    const x = run.metrics;
    section('Closed-loop metrics');
    row('stable', x.stable ? 'yes' : 'no', x.stable ? 'yes' : 'no');
    if (!x.stable && x.unstable_reason) row('why not', x.unstable_reason);
    row('settle time', x.settle_time_s === null || x.settle_time_s === undefined ? 'never' : num(x.settle_time_s, 3, 's'));
    row('overshoot', num(x.overshoot_m, 3, 'm'));
    row('RMS position error', num(x.rms_position_error_m, 3, 'm'));
    row('max position error', num(x.max_position_error_m, 3, 'm'));
    row('final position error', num(x.final_position_error_m, 3, 'm'));
    row('RMS yaw error', num(x.rms_yaw_error_deg, 3, '°'));
    row('max attitude', num(x.max_attitude_deg, 3, '°'));
    row('time saturated', num(100 * x.saturation_fraction, 3, '%'));
    row('max saturation', num(x.max_saturation, 3));
    row('control effort', num(x.control_effort, 3));
    row('command variation', num(x.command_variation_per_s, 3, '/s'));
    row('energy', num(x.energy_J, 4, 'J'));
    if (run.controller_stats) row('controller updates (saturated)', `${run.controller_stats.updates} (${run.controller_stats.saturated_updates})`);
    if (run.controller_stats && run.controller_stats.reference_delay_s > 0) {
      row('reference held back (its governor)', num(run.controller_stats.reference_delay_s, 3, 's'));
    }
  }
  if (run.mission) {
    const x = run.mission;
    section('Mission');
    row('landing error', num(x.landing_error_m, 3, 'm'));
    row('touchdown speed', num(x.touchdown_speed_m_s, 3, 'm/s'));
    if (x.disarmed_at_s !== null && x.disarmed_at_s !== undefined) row('disarmed at', num(x.disarmed_at_s, 4, 's'));
    for (const leg of x.legs || []) {
      if (leg.type === 'transition' || leg.type === 'back-transition') {
        row(`${leg.type}: altitude lost`, num(leg.altitude_loss_m, 3, 'm'));
        row(`${leg.type}: stall margin`, num(leg.stall_margin_deg, 3, '°'));
      }
      if (leg.type === 'cruise') row('cruise: energy per km', num(leg.energy_per_km_J / 1000, 3, 'kJ'));
    }
  }
  section('Run');
  row('status', m.status || '–', m.status === 'completed' ? 'yes' : 'no');
  if (m.reason) rows.push(el('tr', {}, el('td', { colspan: '2', class: 'reason', text: m.reason })));
  row('final time', num(m.t_final, 4, 's'));
  if (m.steps !== undefined) row('integrator steps', String(m.steps));
  if (m.wall_time_s !== undefined) row('wall time', num(m.wall_time_s, 3, 's'));
  row('samples in the page', m.samples && m.samples !== run.n ? `${run.n} of ${m.samples} (${decimation(m)})` : String(run.n));
  if (run.final_state) {
    const f = run.final_state;
    row('final position (NED)', `${num(f[0])}, ${num(f[1])}, ${num(f[2])} m`);
  }
  container.append(el('h2', { text: 'Summary' }), el('table', { class: 'metrics' }, ...rows));
  if (run.metrics && run.metrics.stable_criterion)
    container.append(el('p', { class: 'note', text: `stable: ${run.metrics.stable_criterion}` }));
  if (m.run_dir) container.append(el('p', { class: 'note', text: `run directory: ${m.run_dir}` }));
  if (m.generated_by) container.append(el('p', { class: 'note', text: `made by ${m.generated_by}` }));
}

function hashOptions() {
  const o = {};
  for (const part of window.location.hash.replace(/^#/, '').split('&')) {
    if (!part) continue;
    const [k, v] = part.split('=');
    o[decodeURIComponent(k)] = v === undefined ? true : decodeURIComponent(v);
  }
  return o;
}

function buildReplay(panel, run, plots) {
  const t = run.cols.t;
  const t0 = t[0], t1 = t[t.length - 1];
  const canvas = el('canvas', { id: 'scene' });
  const legend = el('div', { class: 'legend3d' });
  legend.innerHTML = '<span style="background:#1f6feb"></span>flown ' +
    (run.cols.ref_x_N ? '<span style="background:#111"></span>reference ' : '') +
    '<span style="background:#7d8696"></span>ground track ' +
    '<span style="background:#d62728"></span>left <span style="background:#2ca02c"></span>right ' +
    '<span style="background:#1f77b4"></span>tail <span style="background:#ff8c1a"></span>nose';
  const play = el('button', { id: 'play', type: 'button', text: 'Play' });
  const slider = el('input', { id: 'scrub', type: 'range', min: '0', max: '1000', step: '1', value: '0', 'aria-label': 'replay time' });
  const speed = el('select', { id: 'speed', 'aria-label': 'playback speed' });
  for (const s of [0.25, 0.5, 1, 2, 4]) speed.append(el('option', { value: String(s), text: `${s}×` }));
  speed.value = '1';
  const readout = el('span', { id: 'time-readout' });
  const scaleSel = el('select', { id: 'model-scale', 'aria-label': 'model size' });
  const follow = el('input', { id: 'follow', type: 'checkbox' });
  panel.append(el('h2', { text: '3D replay' }), canvas, legend,
    el('div', { class: 'controls' }, play, slider, readout, el('label', {}, 'speed ', speed),
      el('label', {}, 'model size ', scaleSel), el('label', {}, follow, ' follow')));

  const status = {
    webglFirstFrame(check) {
      setStatus('webgl', 'rendered');
      setStatus('webglColors', check.colors);
      setStatus('webglStddev', check.stddev.toFixed(2));
      refreshOverall();
    },
  };
  let scene;
  try {
    scene = buildScene(canvas, run, status);
  } catch (e) {
    setStatus('webgl', 'unavailable');
    addError(`3D replay: ${e && e.message ? e.message : e}`);
    return;
  }
  for (const s of [1, 2, 5, 10, 20, 50, 100]) scaleSel.append(el('option', { value: String(s), text: `${s}×` }));
  scaleSel.value = String(scene.autoScale);
  scaleSel.addEventListener('change', () => { scene.setScale(+scaleSel.value); dirty = true; });
  scene.setScale(scene.autoScale);
  follow.addEventListener('change', () => scene.setFollow(follow.checked));
  let wingNote = '';
  if (scene.wing) {
    legend.insertAdjacentHTML('beforeend', ' <span style="background:#9ba4b1"></span>wing, elevons (left red, right green)');
    wingNote = ` Wing of span ${num(scene.wing.span, 3, 'm')} and chord ${num(scene.wing.chord, 3, 'm')}, drawn rectangular (the ` +
      'geometry gives span and area only); the elevons are drawn as the outboard quarter of the chord at the trailing edge and ' +
      'deflect with η_l, η_r (trailing edge down +).';
    setStatus('wing', 'drawn');
  } else if (scene.wingMissing) {
    wingNote = ' The run has a wing, but its geometry records no wing size, so none is drawn: give `tiltrotor report --vehicle V.yaml`.';
    setStatus('wing', 'missing');
  }
  panel.append(el('p', { class: 'note', text:
    `Drag to orbit, wheel to zoom, right-drag to pan, space to play/pause. NED drawn with altitude up; ${scene.gridNote}. ` +
    `Vehicle layout from ${scene.geometrySource}, drawn ${'\u00d7'}${scene.autoScale} by default (model size); rotor discs of radius ` +
    `${num(scene.rotorRadius, 2, 'm')} (the model has no radius), blades at 1/40 of the true speed.${wingNote}` }));

  const opts = hashOptions();
  let time = t0, playing = false, last = null, dirty = true;
  if (opts.speed && [0.25, 0.5, 1, 2, 4].includes(+opts.speed)) speed.value = String(+opts.speed);
  if (opts.t !== undefined && Number.isFinite(+opts.t)) time = Math.min(t1, Math.max(t0, +opts.t));
  const setPlaying = (p) => {
    playing = p;
    play.textContent = p ? 'Pause' : 'Play';
    setStatus('replayPlaying', p);
    last = null;
  };
  const seek = (x) => { time = Math.min(t1, Math.max(t0, x)); dirty = true; };
  play.addEventListener('click', () => {
    if (!playing && time >= t1) time = t0;
    setPlaying(!playing);
  });
  slider.addEventListener('input', () => { seek(t0 + (t1 - t0) * (+slider.value / 1000)); });
  plots.onSeek = seek;
  window.addEventListener('keydown', (e) => {
    if (e.code === 'Space' && e.target === document.body) { e.preventDefault(); play.click(); }
  });

  function frame(now) {
    let dtSim = 0;
    if (playing) {
      if (last !== null) {
        dtSim = Math.min(0.1, (now - last) / 1000) * +speed.value;
        time += dtSim;
        if (time >= t1) { time = t1; setPlaying(false); }
      }
      last = now;
      dirty = true;
    }
    if (dirty) {
      scene.update(time, dtSim);
      if (t1 > t0 && document.activeElement !== slider) slider.value = String(Math.round(1000 * (time - t0) / (t1 - t0)));
      readout.textContent = `t = ${time.toFixed(2)} s / ${t1.toFixed(2)} s`;
      plots.setTime(time);
      setStatus('replayTime', time.toFixed(3));
      const eta = scene.elevonAngles();
      if (eta) {
        setStatus('elevonsDeg', eta.map((a) => (a * 180 / Math.PI).toFixed(4)).join(','));
        setStatus('elevonsTeDrop', scene.elevonTrailingEdgeDrop().map((z) => z.toExponential(3)).join(','));
      }
      dirty = false;
    }
    scene.render();
    requestAnimationFrame(frame);
  }
  setPlaying(!!opts.autoplay);
  requestAnimationFrame(frame);
}

function main() {
  // Errors caught before the bundle ran (the inline bootstrap in the page) and from now on.
  for (const e of window.__reportErrors || []) addError(e);
  window.__reportOnError = addError;
  const run = loadRunData();
  buildHeader(run);
  buildSummary(document.getElementById('summary'), run);
  const plotHost = { onSeek: () => {} };
  const plots = buildPlots(document.getElementById('plots'), run, (x) => plotHost.onSeek(x));
  const timeline = buildTimeline(document.getElementById('plots'), run, (x) => plotHost.onSeek(x));
  plotHost.setTime = timeline ? (x) => { plots.setTime(x); timeline.setTime(x); } : plots.setTime;
  setStatus('plots', plots.count);
  setStatus('missionLegs', timeline ? timeline.count : 0);
  setStatus('modes', timeline ? timeline.modes : 0);
  buildReplay(document.getElementById('replay'), run, plotHost);
  let timer = null;
  window.addEventListener('resize', () => { clearTimeout(timer); timer = setTimeout(() => plots.resize(), 100); });
  refreshOverall();
}

try {
  if (document.readyState === 'loading') document.addEventListener('DOMContentLoaded', () => { try { main(); } catch (e) { addError(e && e.stack ? e.stack : e); } });
  else main();
} catch (e) {
  addError(e && e.stack ? e.stack : e);
}
