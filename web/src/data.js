// SPDX-License-Identifier: GPL-3.0-or-later
// The run data embedded in the page by `tiltrotor report` (apps/commands/report.cpp):
//   { meta: {...}, metrics: {...} | null, controller_stats: {...} | null, geometry: {...} | null,
//     columns: { name: [numbers...] | number } }   (a number = a column that is constant)
// Column names are those of trajectory.csv: t, the 12 states x y z u v w phi theta psi p q r (SI, rad),
// the actual actuators omega_l omega_r omega_b delta_l delta_r, the commands cmd_*, the reference
// ref_* (closed loop) and per-component wrenches <component>_{M,F}{x,y,z}_B.

export function loadRunData() {
  const el = document.getElementById('run-data');
  if (!el) throw new Error('the page has no run data (#run-data)');
  const d = JSON.parse(el.textContent);
  const t = d.columns.t;
  if (!Array.isArray(t) || t.length < 1) throw new Error('run data: no time column');
  const n = t.length;
  const cols = {};
  for (const [name, v] of Object.entries(d.columns)) {
    cols[name] = Array.isArray(v) ? v.map((x) => (x === null ? NaN : x)) : new Array(n).fill(v);
  }
  // ψ is logged wrapped to (−π, π]: unwrap it so a turn is a line and the replay interpolates it.
  for (const name of ['psi', 'ref_psi']) if (cols[name]) cols[name] = unwrap(cols[name]);
  return { ...d, cols, n };
}

export function unwrap(a) {
  const out = a.slice();
  let offset = 0;
  for (let i = 1; i < a.length; i++) {
    const d = a[i] - a[i - 1];
    if (d > Math.PI) offset -= 2 * Math.PI;
    else if (d < -Math.PI) offset += 2 * Math.PI;
    out[i] = a[i] + offset;
  }
  return out;
}

/// Index i and weight w with t[i] <= time <= t[i+1], time = (1−w) t[i] + w t[i+1] (clamped).
export function locate(t, time) {
  const n = t.length;
  if (n === 1 || time <= t[0]) return { i: 0, w: 0 };
  if (time >= t[n - 1]) return { i: n - 2, w: 1 };
  let lo = 0, hi = n - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (t[mid] <= time) lo = mid; else hi = mid;
  }
  const span = t[lo + 1] - t[lo];
  return { i: lo, w: span > 0 ? (time - t[lo]) / span : 0 };
}

export function sample(col, loc) {
  if (!col) return 0;
  if (col.length === 1) return col[0];
  return col[loc.i] + (col[loc.i + 1] - col[loc.i]) * loc.w;
}
