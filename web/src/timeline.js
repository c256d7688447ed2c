// SPDX-License-Identifier: GPL-3.0-or-later
// The mission's leg timeline under the plots (summary.json "mission".legs, a `mission` reference):
// one segment per leg on the run's time axis, labelled with the leg and what it measured (altitude
// lost, stall margin, mean shaft power); a marker follows the replay time, and a click on a leg seeks
// the replay to its start.

const LEG_COLORS = { takeoff: '#8c564b', hover: '#7f7f7f', transition: '#ff7f0e', cruise: '#1f77b4',
  'back-transition': '#9467bd', land: '#2ca02c' };

const fixed = (v, d, unit) => (typeof v === 'number' && Number.isFinite(v) ? `${v.toFixed(d)} ${unit}` : null);

/// What a leg's tooltip and caption say: its span and its measured figures.
function describe(leg) {
  const parts = [`${leg.type} ${leg.t_start_s.toFixed(1)}–${leg.t_end_s.toFixed(1)} s`];
  const loss = fixed(leg.altitude_loss_m, 2, 'm');
  if (loss && leg.type !== 'land') parts.push(`lost ${loss}`);
  const margin = fixed(leg.stall_margin_deg, 1, '°');
  if (margin) parts.push(`stall margin ${margin}`);
  const power = fixed(leg.mean_power_W, 1, 'W');
  if (power) parts.push(power);
  return parts.join(', ');
}

export function buildTimeline(container, run, onSeek) {
  const legs = (run.mission && Array.isArray(run.mission.legs)) ? run.mission.legs : [];
  const t = run.cols.t;
  if (!legs.length || !t || !t.length) return null;
  const t0 = t[0], t1 = t[t.length - 1] > t0 ? t[t.length - 1] : t0 + 1;
  const share = (time) => 100 * (Math.min(t1, Math.max(t0, time)) - t0) / (t1 - t0);
  const pct = (time) => `${share(time).toFixed(4)}%`;
  const box = document.createElement('div');
  box.className = 'timeline-box';
  const title = document.createElement('div');
  title.className = 'timeline-title';
  title.textContent = 'Mission legs (click one to replay it)';
  const bar = document.createElement('div');
  bar.className = 'timeline';
  for (const leg of legs) {
    const seg = document.createElement('div');
    seg.className = 'leg';
    seg.dataset.leg = leg.type;
    seg.style.left = pct(leg.t_start_s);
    seg.style.width = `${(share(leg.t_end_s) - share(leg.t_start_s)).toFixed(4)}%`;
    seg.style.background = LEG_COLORS[leg.type] || '#999';
    seg.title = describe(leg);
    seg.textContent = leg.type;
    seg.addEventListener('click', () => onSeek(leg.t_start_s));
    bar.appendChild(seg);
  }
  const marker = document.createElement('div');
  marker.className = 'time-marker';
  bar.appendChild(marker);
  const captions = document.createElement('ul');
  captions.className = 'timeline-legs';
  for (const leg of legs) {
    const li = document.createElement('li');
    li.textContent = describe(leg);
    captions.appendChild(li);
  }
  box.append(title, bar, captions);
  container.appendChild(box);
  return {
    count: legs.length,
    setTime(time) { marker.style.left = pct(time); },
  };
}
