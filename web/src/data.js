// SPDX-License-Identifier: GPL-3.0-or-later
// The run data embedded in the page by `tiltrotor report` (apps/commands/report.cpp):
//   { meta: {...}, metrics: {...} | null, controller_stats: {...} | null, geometry: {...} | null,
//     limits: { source, channels: { omega_l: [min, max], ... } } | null   (SI: rad/s, rad),
//     columns: { name: [numbers...] | number } }   (a number = a column that is constant)
// Column names are those of trajectory.csv: t, the 12 states x y z u v w phi theta psi p q r (SI, rad),
// the actual actuators omega_l omega_r omega_b delta_l delta_r, the commands cmd_*, the reference
// ref_* (closed loop) and per-component wrenches <component>_{M,F}{x,y,z}_B. A vehicle with elevons adds
// eta_l eta_r (and cmd_eta_*); a run with a `wing` component also carries the wind wind_{x,y,z}_N, from
// which the page derives the air data air_V_a, air_alpha, air_beta. A closed-loop run has its position
// error too, pos_err_{x,y,z}_N = p − p_ref and pos_err_m = |p − p_ref| (computed by report.cpp from every
// sample). A long run's rows are min-max decimated (meta.decimation: each bucket's first, last, minimum
// and maximum of every column), so the time steps are uneven.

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
  // A winged run (a `wing` component): its air data, as derived columns air_V_a, air_alpha, air_beta.
  if (cols.wing_Mx_B && cols.wind_x_N && cols.wind_y_N && cols.wind_z_N) Object.assign(cols, airData(cols, n));
  return { ...d, cols, n };
}

/// Air data (VTOL_SPEC §2): v_a = V − Rᵀ w_N, the body velocity u v w minus the wind (NED) rotated into
/// body axes by R_NB = Rz(ψ) Ry(θ) Rx(φ); V_a = |v_a|, α = atan2(w_a, u_a) (NaN where V_xz = 0) and
/// β = atan2(v_a, V_xz) (NaN where V_a = 0). Angles in rad.
export function airData(cols, n) {
  const V = new Array(n), alpha = new Array(n), beta = new Array(n);
  for (let i = 0; i < n; i++) {
    const cf = Math.cos(cols.phi[i]), sf = Math.sin(cols.phi[i]);
    const ct = Math.cos(cols.theta[i]), st = Math.sin(cols.theta[i]);
    const cp = Math.cos(cols.psi[i]), sp = Math.sin(cols.psi[i]);
    const wn = cols.wind_x_N[i], we = cols.wind_y_N[i], wd = cols.wind_z_N[i];
    // Rᵀ w: the rows of Rᵀ are the columns of R_NB (the body axes in NED).
    const wx = ct * cp * wn + ct * sp * we - st * wd;
    const wy = (sf * st * cp - cf * sp) * wn + (sf * st * sp + cf * cp) * we + sf * ct * wd;
    const wz = (cf * st * cp + sf * sp) * wn + (cf * st * sp - sf * cp) * we + cf * ct * wd;
    const ua = cols.u[i] - wx, va = cols.v[i] - wy, wa = cols.w[i] - wz;
    const vxz = Math.hypot(ua, wa);
    V[i] = Math.hypot(ua, va, wa);
    alpha[i] = vxz > 0 ? Math.atan2(wa, ua) : NaN;
    beta[i] = V[i] > 0 ? Math.atan2(va, vxz) : NaN;
  }
  return { air_V_a: V, air_alpha: alpha, air_beta: beta };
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
