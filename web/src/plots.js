// SPDX-License-Identifier: GPL-3.0-or-later
// Interactive time plots (uPlot): hover shows the values in the legend, drag selects a time range to
// zoom, the mouse wheel zooms about the cursor, shift+drag pans, double-click resets. The cursors of
// all plots are linked, a red line marks the replay time, and a click sets the replay time.
/*! uPlot v1.6.32 | Copyright (c) 2022 Leon Sorokin | MIT License | github.com/leeoniya/uPlot */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

export const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#17becf', '#e377c2'];
const DEG = 180 / Math.PI;

/// `hex` (#rrggbb) at opacity `alpha`.
function tint(hex, alpha) {
  const v = parseInt(hex.slice(1), 16);
  return `rgba(${v >> 16}, ${(v >> 8) & 255}, ${v & 255}, ${alpha})`;
}

// As in `tiltrotor plot`: what was asked for (a reference, a command) is a wide, light line of the
// channel's colour under what happened (the state, the actuator), a narrow line in the full colour, so the
// two differ in width and shade and the narrow one shows inside the wide one where they coincide. The
// vehicle's actuator limits are thin dashed dark-red lines. uPlot draws its series in order, so each chart
// lists its limits first, then its demands, then the actual values: nothing covers what it should reveal.
const ACTUAL_WIDTH = 1.5;
const demanded = (color) => ({ color: tint(color, 0.3), width: 5, role: 'demanded' });
const LIMIT = { color: '#7f0000', width: 1, dash: [5, 3], role: 'limit' };

/// A chart's series in drawing order: the limits of its channels (from run.limits), the demands, the
/// actual values. `channels`: { col, label, color, demand (its reference or command column), demandLabel,
/// k (scale to the chart's unit) }.
function layered(channels, limits) {
  const ranges = [];  // distinct [min, max] of the channels that have limits, with the channels' labels
  for (const c of channels) {
    const r = limits[c.col];
    if (!r) continue;
    const same = ranges.find((x) => x.range[0] === r[0] && x.range[1] === r[1]);
    if (same) same.labels.push(c.label); else ranges.push({ range: r, labels: [c.label], k: c.k || 1 });
  }
  const limitSeries = ranges.flatMap(({ range, labels, k }) => {
    const which = ranges.length > 1 ? ` (${labels.join(', ')})` : '';
    return [{ value: range[0] * k, label: `limit min ${fmt(range[0] * k)}${which}`, ...LIMIT },
      { value: range[1] * k, label: `limit max ${fmt(range[1] * k)}${which}`, ...LIMIT }];
  });
  return [...limitSeries,
    ...channels.filter((c) => c.demand).map((c) => ({ col: c.demand, label: c.demandLabel, k: c.k, ...demanded(c.color) })),
    ...channels.map((c) => ({ col: c.col, label: c.label, k: c.k, color: c.color, width: ACTUAL_WIDTH, role: 'actual' }))];
}

/// The figures of `tiltrotor plot` (scripts/tiltrotor_plot.py), as interactive plots. Limits: run.limits.channels.
function plotSpecs(cols, limits) {
  const specs = [];
  const comps = Object.keys(cols).filter((n) => n.endsWith('_Mx_B')).map((n) => n.slice(0, -5));
  const plain = (series) => series.map((s) => ({ width: ACTUAL_WIDTH, role: 'actual', ...s }));
  // North, east and altitude on charts of their own (their magnitudes differ by orders).
  for (const [id, col, label, color, k] of [['north', 'x', 'north x', COLORS[0], 1], ['east', 'y', 'east y', COLORS[1], 1],
    ['altitude', 'z', 'altitude −z', COLORS[2], -1]]) {
    specs.push({ id, title: `Position: ${label} (NED) vs reference`, unit: 'm', series: layered([
      { col, label, color, k, demand: `ref_${col}_N`, demandLabel: `reference ${label}` }], {}) });
  }
  // A closed-loop run's position error (report.cpp adds the columns from every sample): per axis, and
  // the distance; altitude error + above the reference.
  specs.push({ id: 'position_error', title: 'Position error p − p_ref (closed loop)', unit: 'm', series: plain([
    { col: 'pos_err_x_N', label: 'x − x_ref', color: COLORS[0], width: 1 },
    { col: 'pos_err_y_N', label: 'y − y_ref', color: COLORS[1], width: 1 },
    { col: 'pos_err_z_N', label: 'altitude − ref', color: COLORS[2], width: 1, k: -1 },
    { col: 'pos_err_m', label: '|p − p_ref|', color: '#000000', width: 2 },
  ]) });
  specs.push({ id: 'velocity', title: 'Body velocity v_NB_B (FRD)', unit: 'm/s', series: plain([
    { col: 'u', label: 'u forward', color: COLORS[0] },
    { col: 'v', label: 'v right', color: COLORS[1] },
    { col: 'w', label: 'w down', color: COLORS[2] },
  ]) });
  specs.push({ id: 'attitude', title: 'Attitude (Euler Z-Y-X, ψ unwrapped)', unit: 'deg', series: layered([
    { col: 'phi', label: 'roll φ', color: COLORS[0], k: DEG },
    { col: 'theta', label: 'pitch θ', color: COLORS[1], k: DEG },
    { col: 'psi', label: 'yaw ψ', color: COLORS[2], k: DEG, demand: 'ref_psi', demandLabel: 'reference yaw' },
  ], {}) });
  specs.push({ id: 'rates', title: 'Body rates w_NB_B', unit: 'deg/s', series: plain([
    { col: 'p', label: 'p', color: COLORS[0], k: DEG },
    { col: 'q', label: 'q', color: COLORS[1], k: DEG },
    { col: 'r', label: 'r', color: COLORS[2], k: DEG },
  ]) });
  const actuators = (names, symbol, k) => names.map(([col, side], i) => ({
    col, label: `${symbol} ${side}`, color: COLORS[i], k, demand: `cmd_${col}`, demandLabel: `${symbol} ${side} commanded` }));
  const legendNote = '(wide light: commanded, narrow: actual, dashed: limits)';
  specs.push({ id: 'rotor_speeds', title: `Rotor speeds ${legendNote}`, unit: 'rad/s',
    series: layered(actuators([['omega_l', 'left'], ['omega_r', 'right'], ['omega_b', 'back']], 'ω'), limits) });
  specs.push({ id: 'tilts', title: `Tilt angles ${legendNote}`, unit: 'deg',
    series: layered(actuators([['delta_l', 'left'], ['delta_r', 'right']], 'δ', DEG), limits) });
  // Seven-input vehicles (VTOL_SPEC §1): the elevons, and the air data of a winged run (§2).
  specs.push({ id: 'elevons', title: `Elevons, trailing edge down + ${legendNote}`, unit: 'deg',
    series: layered(actuators([['eta_l', 'left'], ['eta_r', 'right']], 'η', DEG), limits) });
  specs.push({ id: 'air_data', title: 'Air data: airspeed V_a (left axis), angle of attack α and sideslip β (right axis)',
    unit: 'V_a [m/s]', unit2: 'α, β [deg]', series: plain([
      { col: 'air_V_a', label: 'V_a [m/s]', color: COLORS[0] },
      { col: 'air_alpha', label: 'α [deg]', color: COLORS[1], k: DEG, scale: 'y2' },
      { col: 'air_beta', label: 'β [deg]', color: COLORS[2], k: DEG, scale: 'y2' },
    ]) });
  for (const [a, name] of [['x', 'Roll'], ['y', 'Pitch'], ['z', 'Yaw']]) {
    specs.push({ id: `moment_${a}`, title: `${name} moment M${a} per component (body FRD)`, unit: 'N m',
      series: plain(comps.map((c, i) => ({ col: `${c}_M${a}_B`, label: c.replace(/_/g, ' '), color: COLORS[i % COLORS.length] }))) });
  }
  return specs;
}

function fmt(v) {
  if (v == null || !Number.isFinite(v)) return '–';
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e5) ? v.toExponential(3) : v.toPrecision(4).replace(/(\.\d*?)0+$/, '$1').replace(/\.$/, '');
}

/// Wheel zoom about the cursor and shift+drag pan, on the x (time) axis.
function zoomPanPlugin(tMin, tMax) {
  const clamp = (lo, hi) => {
    const w = Math.min(hi - lo, tMax - tMin);
    if (lo < tMin) { lo = tMin; hi = lo + w; }
    if (hi > tMax) { hi = tMax; lo = hi - w; }
    return [lo, hi];
  };
  return { hooks: { ready: (u) => {
    const over = u.over;
    over.addEventListener('wheel', (e) => {
      e.preventDefault();
      const { min, max } = u.scales.x;
      const rect = over.getBoundingClientRect();
      const at = u.posToVal(e.clientX - rect.left, 'x');
      const f = e.deltaY < 0 ? 0.8 : 1.25;
      const [lo, hi] = clamp(at - (at - min) * f, at + (max - at) * f);
      u.setScale('x', { min: lo, max: hi });
    }, { passive: false });
    // Capture on the parent so uPlot's own drag-to-zoom does not see a shift+drag.
    over.parentNode.addEventListener('mousedown', (e) => {
      if (!e.shiftKey || e.button !== 0) return;
      e.stopPropagation(); e.preventDefault();
      const x0 = e.clientX, { min, max } = u.scales.x;
      const perPx = (max - min) / over.clientWidth;
      const move = (m) => { const [lo, hi] = clamp(min - (m.clientX - x0) * perPx, max - (m.clientX - x0) * perPx); u.setScale('x', { min: lo, max: hi }); };
      const up = () => { window.removeEventListener('mousemove', move); window.removeEventListener('mouseup', up); };
      window.addEventListener('mousemove', move); window.addEventListener('mouseup', up);
    }, true);
  } } };
}

/// Build every plot that has data into `container`; `onSeek(t)` is called when a plot is clicked.
/// Returns { count, setTime(t), resize() }.
export function buildPlots(container, run, onSeek) {
  const { cols } = run;
  const t = cols.t;
  const tMin = t[0], tMax = t[t.length - 1] > t[0] ? t[t.length - 1] : t[0] + 1;
  const plots = [];
  const sync = uPlot.sync('tiltrotor');
  let now = tMin;
  const place = () => {
    for (const p of plots) {
      const x = p.u.valToPos(now, 'x');
      const visible = Number.isFinite(x) && x >= 0 && x <= p.u.over.clientWidth;
      p.marker.style.display = visible ? 'block' : 'none';
      if (visible) p.marker.style.left = `${x - 1}px`;
    }
  };
  const limits = (run.limits && run.limits.channels) || {};
  for (const spec of plotSpecs(cols, limits)) {
    // A chart is drawn if the run has one of its data columns (its limits alone are no reason).
    if (!spec.series.some((s) => s.role !== 'limit' && cols[s.col])) continue;
    const series = spec.series.filter((s) => s.role === 'limit' || cols[s.col]);
    const box = document.createElement('div');
    box.className = 'plot';
    box.dataset.plot = spec.id;
    container.appendChild(box);
    // (A non-finite value, e.g. α where it is undefined, is a gap: null for uPlot.)
    const data = [t, ...series.map((s) => (s.role === 'limit' ? t.map(() => s.value)
      : cols[s.col].map((v) => (Number.isFinite(v) ? (s.k ? v * s.k : v) : null))))];
    const opts = {
      title: spec.title,
      width: Math.max(300, box.clientWidth - 12),
      height: 250,
      scales: { x: { time: false, min: tMin, max: tMax } },
      series: [{ label: 't [s]', value: (u, v) => fmt(v) },
        ...series.map((s) => ({ label: s.label, stroke: s.color, width: s.width, dash: s.dash,
          value: (u, v) => fmt(v), points: { show: false }, ...(s.scale ? { scale: s.scale } : {}) }))],
      axes: [{ label: 'time t [s]', labelSize: 18, size: 36, grid: { stroke: '#e9ecf0' } },
        { label: spec.unit, labelSize: 18, size: 58, grid: { stroke: '#e9ecf0' } },
        // A second quantity on the right (the air data's angles), without a second grid.
        ...(spec.unit2 && series.some((s) => s.scale === 'y2')
          ? [{ scale: 'y2', side: 1, label: spec.unit2, labelSize: 18, size: 58, grid: { show: false } }] : [])],
      cursor: { sync: { key: sync.key }, drag: { x: true, y: false, setScale: true } },
      legend: { live: true },
      plugins: [zoomPanPlugin(tMin, tMax)],
      hooks: { setScale: [() => place()] },
    };
    const u = new uPlot(opts, data, box);
    box.uplot = u;  // the chart as drawn, for the browser console and web/test/check_report.mjs
    const marker = document.createElement('div');
    marker.className = 'time-marker';
    u.over.appendChild(marker);
    let downX = null;
    u.over.addEventListener('mousedown', (e) => { downX = e.clientX; });
    u.over.addEventListener('click', (e) => {
      if (downX !== null && Math.abs(e.clientX - downX) < 3 && u.cursor.left >= 0) onSeek(u.posToVal(u.cursor.left, 'x'));
      downX = null;
    });
    plots.push({ u, box, marker });
  }
  return {
    count: plots.length,
    setTime(time) { now = time; place(); },
    resize() {
      for (const p of plots) p.u.setSize({ width: Math.max(300, p.box.clientWidth - 12), height: 250 });
      place();
    },
  };
}
