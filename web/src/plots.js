// SPDX-License-Identifier: GPL-3.0-or-later
// Interactive time plots (uPlot): hover shows the values in the legend, drag selects a time range to
// zoom, the mouse wheel zooms about the cursor, shift+drag pans, double-click resets. The cursors of
// all plots are linked, a red line marks the replay time, and a click sets the replay time.
/*! uPlot v1.6.32 | Copyright (c) 2022 Leon Sorokin | MIT License | github.com/leeoniya/uPlot */
import uPlot from 'uplot';
import 'uplot/dist/uPlot.min.css';

export const COLORS = ['#1f77b4', '#d62728', '#2ca02c', '#9467bd', '#ff7f0e', '#8c564b', '#17becf', '#e377c2'];
const DEG = 180 / Math.PI;

/// The figures of `tiltrotor plot` (scripts/tiltrotor_plot.py), as interactive plots.
function plotSpecs(cols) {
  const specs = [];
  const comps = Object.keys(cols).filter((n) => n.endsWith('_Mx_B')).map((n) => n.slice(0, -5));
  const ref = { dash: [6, 4], width: 1.3 };
  specs.push({ id: 'position', title: 'Position (NED) vs reference', unit: 'm', series: [
    { col: 'x', label: 'north x', color: COLORS[0] },
    { col: 'ref_x_N', label: 'ref north', color: COLORS[0], ...ref },
    { col: 'y', label: 'east y', color: COLORS[1] },
    { col: 'ref_y_N', label: 'ref east', color: COLORS[1], ...ref },
    { col: 'z', label: 'altitude −z', color: COLORS[2], k: -1 },
    { col: 'ref_z_N', label: 'ref altitude', color: COLORS[2], k: -1, ...ref },
  ] });
  specs.push({ id: 'velocity', title: 'Body velocity v_NB_B (FRD)', unit: 'm/s', series: [
    { col: 'u', label: 'u forward', color: COLORS[0] },
    { col: 'v', label: 'v right', color: COLORS[1] },
    { col: 'w', label: 'w down', color: COLORS[2] },
  ] });
  specs.push({ id: 'attitude', title: 'Attitude (Euler Z-Y-X, ψ unwrapped)', unit: 'deg', series: [
    { col: 'phi', label: 'roll φ', color: COLORS[0], k: DEG },
    { col: 'theta', label: 'pitch θ', color: COLORS[1], k: DEG },
    { col: 'psi', label: 'yaw ψ', color: COLORS[2], k: DEG },
    { col: 'ref_psi', label: 'ref yaw', color: COLORS[2], k: DEG, ...ref },
  ] });
  specs.push({ id: 'rates', title: 'Body rates w_NB_B', unit: 'deg/s', series: [
    { col: 'p', label: 'p', color: COLORS[0], k: DEG },
    { col: 'q', label: 'q', color: COLORS[1], k: DEG },
    { col: 'r', label: 'r', color: COLORS[2], k: DEG },
  ] });
  specs.push({ id: 'rotor_speeds', title: 'Rotor speeds (solid actual, dashed commanded)', unit: 'rad/s', series: [
    { col: 'omega_l', label: 'ω left', color: COLORS[0] },
    { col: 'cmd_omega_l', label: 'cmd left', color: COLORS[0], ...ref },
    { col: 'omega_r', label: 'ω right', color: COLORS[1] },
    { col: 'cmd_omega_r', label: 'cmd right', color: COLORS[1], ...ref },
    { col: 'omega_b', label: 'ω back', color: COLORS[2] },
    { col: 'cmd_omega_b', label: 'cmd back', color: COLORS[2], ...ref },
  ] });
  specs.push({ id: 'tilts', title: 'Tilt angles (solid actual, dashed commanded)', unit: 'deg', series: [
    { col: 'delta_l', label: 'δ left', color: COLORS[0], k: DEG },
    { col: 'cmd_delta_l', label: 'cmd left', color: COLORS[0], k: DEG, ...ref },
    { col: 'delta_r', label: 'δ right', color: COLORS[1], k: DEG },
    { col: 'cmd_delta_r', label: 'cmd right', color: COLORS[1], k: DEG, ...ref },
  ] });
  // Seven-input vehicles (VTOL_SPEC §1): the elevons, and the air data of a winged run (§2).
  specs.push({ id: 'elevons', title: 'Elevons, trailing edge down + (solid actual, dashed commanded)', unit: 'deg', series: [
    { col: 'eta_l', label: 'η left', color: COLORS[0], k: DEG },
    { col: 'cmd_eta_l', label: 'cmd left', color: COLORS[0], k: DEG, ...ref },
    { col: 'eta_r', label: 'η right', color: COLORS[1], k: DEG },
    { col: 'cmd_eta_r', label: 'cmd right', color: COLORS[1], k: DEG, ...ref },
  ] });
  specs.push({ id: 'air_data', title: 'Air data: airspeed V_a (left axis), angle of attack α and sideslip β (right axis)',
    unit: 'V_a [m/s]', unit2: 'α, β [deg]', series: [
      { col: 'air_V_a', label: 'V_a [m/s]', color: COLORS[0] },
      { col: 'air_alpha', label: 'α [deg]', color: COLORS[1], k: DEG, scale: 'y2' },
      { col: 'air_beta', label: 'β [deg]', color: COLORS[2], k: DEG, scale: 'y2' },
    ] });
  for (const [a, name] of [['x', 'Roll'], ['y', 'Pitch'], ['z', 'Yaw']]) {
    specs.push({ id: `moment_${a}`, title: `${name} moment M${a} per component (body FRD)`, unit: 'N m',
      series: comps.map((c, i) => ({ col: `${c}_M${a}_B`, label: c.replace(/_/g, ' '), color: COLORS[i % COLORS.length] })) });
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
  for (const spec of plotSpecs(cols)) {
    const series = spec.series.filter((s) => cols[s.col]);
    if (!series.length) continue;
    const box = document.createElement('div');
    box.className = 'plot';
    box.dataset.plot = spec.id;
    container.appendChild(box);
    // (A non-finite value, e.g. α where it is undefined, is a gap: null for uPlot.)
    const data = [t, ...series.map((s) => cols[s.col].map((v) => (Number.isFinite(v) ? (s.k ? v * s.k : v) : null)))];
    const opts = {
      title: spec.title,
      width: Math.max(300, box.clientWidth - 12),
      height: 250,
      scales: { x: { time: false, min: tMin, max: tMax } },
      series: [{ label: 't [s]', value: (u, v) => fmt(v) },
        ...series.map((s) => ({ label: s.label, stroke: s.color, width: s.width || 1.6, dash: s.dash,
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
