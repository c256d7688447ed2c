// SPDX-License-Identifier: GPL-3.0-or-later
// The mission's leg timeline under the plots (summary.json "mission".legs, a `mission` reference):
// one segment per leg on the run's time axis, labelled with the leg and what it measured (altitude
// lost, stall margin, mean shaft power), and below it the controller's modes if it has a mode machine
// (summary.json "mode_timeline", px4-style); a marker follows the replay time, and a click on a
// segment seeks the replay to its start.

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

const MODE_COLORS = { MC: '#7f7f7f', FRONT_P1: '#ff7f0e', FRONT_P2: '#d62728', FW: '#1f77b4', BACK: '#9467bd',
  QUADCHUTE: '#000000' };

export function buildTimeline(container, run, onSeek) {
  const legs = (run.mission && Array.isArray(run.mission.legs)) ? run.mission.legs : [];
  const t = run.cols.t;
  if (!legs.length || !t || !t.length) return null;
  const modes = Array.isArray(run.mode_timeline) ? run.mode_timeline : [];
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
  const markers = [];
  const addMarker = (strip) => {
    const m = document.createElement('div');
    m.className = 'time-marker';
    strip.appendChild(m);
    markers.push(m);
  };
  addMarker(bar);
  // The controller's modes, each from its switch to the next (the last to the run's end).
  let modeBar = null;
  if (modes.length) {
    modeBar = document.createElement('div');
    modeBar.className = 'timeline modes';
    modes.forEach((m, k) => {
      const end = k + 1 < modes.length ? modes[k + 1].t_s : t1;
      const seg = document.createElement('div');
      seg.className = 'mode';
      seg.dataset.mode = m.mode;
      seg.style.left = pct(m.t_s);
      seg.style.width = `${(share(end) - share(m.t_s)).toFixed(4)}%`;
      seg.style.background = MODE_COLORS[m.mode] || '#999';
      seg.title = `${m.mode} from ${m.t_s.toFixed(2)} s`;
      seg.textContent = m.mode;
      seg.addEventListener('click', () => onSeek(m.t_s));
      modeBar.appendChild(seg);
    });
    addMarker(modeBar);
  }
  const captions = document.createElement('ul');
  captions.className = 'timeline-legs';
  for (const leg of legs) {
    const li = document.createElement('li');
    li.textContent = describe(leg);
    captions.appendChild(li);
  }
  box.append(title, bar);
  if (modeBar) {
    const modeTitle = document.createElement('div');
    modeTitle.className = 'timeline-title';
    modeTitle.textContent = 'Controller modes';
    box.append(modeTitle, modeBar);
  }
  box.append(captions);
  container.appendChild(box);
  return {
    count: legs.length,
    modes: modes.length,
    setTime(time) { for (const m of markers) m.style.left = pct(time); },
  };
}
