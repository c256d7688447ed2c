// SPDX-License-Identifier: GPL-3.0-or-later
// The ground station of scripts/ardupilot-flight.sh: flies ArduPlane SITL (on tiltrotor's physics)
// through a mission over MAVLink, with node-mavlink (npm) doing the packing and parsing:
//   arm in QLOITER on the ground, climb to 15 m, hold 20 s, then AUTO: VTOL take-off, transition,
//   two fixed-wing waypoints, VTOL landing at home.
// Listens on UDP 127.0.0.1:PORT (ArduPilot's `--serial0 udpclient:127.0.0.1:PORT`), answers the
// autopilot's address. Writes what it saw to OUT (JSON): times are the autopilot's (time_boot_ms),
// so they do not depend on --speedup. Exit 0 when the mission ran to the landing, 1 otherwise.
//   node ardupilot_flight.mjs PORT OUT.json
import dgram from 'node:dgram';
import fs from 'node:fs';
import { PassThrough } from 'node:stream';
import {
  MavLinkPacketSplitter, MavLinkPacketParser, MavLinkProtocolV2, minimal, common, ardupilotmega,
} from 'node-mavlink';

const [port, outFile] = [Number(process.argv[2] ?? 14550), process.argv[3] ?? 'flight.json'];
const REGISTRY = { ...minimal.REGISTRY, ...common.REGISTRY, ...ardupilotmega.REGISTRY };
const MODES = { FBWA: 5, AUTO: 10, QHOVER: 18, QLOITER: 19, QLAND: 20 };
const HOME = { lat: -35.363262, lon: 149.165237 };  // ArduPilot SITL's default home (CMAC)
const TAKEOFF_ALT = 15, HOLD_S = 20, CRUISE_ALT = 30;

const log = (...a) => console.log(`[flight ${(now() / 1000).toFixed(1)} s]`, ...a);
const record = { statustext: [], modes: [], hold: null, phases: {}, result: 'incomplete' };
const state = { peer: null, boot_ms: 0, alt: NaN, lat: NaN, lon: NaN, armed: false, mode: -1, airspeed: NaN,
                landed: 0, vtol: 0, missionRequested: new Set(), acks: [] };
const now = () => state.boot_ms;
let lastReport = 0;
/// A status line every 10 s of autopilot time.
function report() {
  if (now() - lastReport < 10000) return;
  lastReport = now();
  log(`mode ${state.mode} ${state.armed ? 'armed' : 'disarmed'}, altitude ${state.alt.toFixed(1)} m, ` +
      `airspeed ${state.airspeed.toFixed(1)} m/s, ${distanceFromHome().toFixed(1)} m from home`);
}

// ---- the link ---------------------------------------------------------------------------------------
const socket = dgram.createSocket('udp4');
const input = new PassThrough();
const protocol = new MavLinkProtocolV2(255, 190);  // a ground station's ids (ArduPilot's SYSID_MYGCS is 255)
let seq = 0;
function send(msg) {
  if (!state.peer) return;
  const buf = protocol.serialize(msg, seq++ & 255);
  socket.send(buf, state.peer.port, state.peer.address);
}
socket.on('message', (buf, rinfo) => { state.peer ??= rinfo; input.write(buf); });
input.pipe(new MavLinkPacketSplitter()).pipe(new MavLinkPacketParser()).on('data', (packet) => {
  const clazz = REGISTRY[packet.header.msgid];
  if (!clazz || packet.header.sysid !== 1) return;
  const m = packet.protocol.data(packet.payload, clazz);
  switch (clazz) {
    case minimal.Heartbeat:
      if (packet.header.compid !== 1) break;
      state.armed = (m.baseMode & 128) !== 0;
      if (m.customMode !== state.mode) { record.modes.push({ t_ms: now(), mode: m.customMode }); state.mode = m.customMode; }
      break;
    case common.SystemTime: state.boot_ms = m.timeBootMs; break;
    case common.GlobalPositionInt:
      state.boot_ms = m.timeBootMs; state.alt = m.relativeAlt / 1000; state.lat = m.lat / 1e7; state.lon = m.lon / 1e7;
      report();
      break;
    case common.VfrHud: state.airspeed = m.airspeed; break;
    case common.ExtendedSysState: state.landed = m.landedState; state.vtol = m.vtolState; break;
    case common.StatusText:
      record.statustext.push({ t_ms: now(), text: m.text });
      log('autopilot:', m.text);
      break;
    case common.MissionRequestInt: case common.MissionRequest: state.missionRequested.add(m.seq); break;
    case common.MissionAck: state.acks.push(m.type); break;
    default: break;
  }
});

// ---- helpers ----------------------------------------------------------------------------------------
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));
/// Wait (wall clock, polling) until cond() or fail after timeout_s of wall time.
async function until(cond, what, timeout_s) {
  const end = Date.now() + 1000 * timeout_s;
  while (!cond()) {
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await sleep(20);
  }
}
function command(cmd, params = []) {
  const c = new common.CommandLong();
  c.targetSystem = 1; c.targetComponent = 1; c.command = cmd; c.confirmation = 0;
  [c._param1, c._param2, c._param3, c._param4, c._param5, c._param6, c._param7] = [0, 0, 0, 0, 0, 0, 0].map((z, i) => params[i] ?? z);
  send(c);
}
const setMode = (mode) => command(common.MavCmd.DO_SET_MODE, [1, mode]);
function interval(msgid, hz) { command(common.MavCmd.SET_MESSAGE_INTERVAL, [msgid, 1e6 / hz]); }
let throttle = 1000;  // low for arming (a plane arms with its throttle at neutral: low)
function rc() {  // sticks centred, throttle as set; ArduPilot drops an override after RC_OVERRIDE_TIME (3 s)
  const r = new common.RcChannelsOverride();
  r.targetSystem = 1; r.targetComponent = 1;
  r.chan1Raw = 1500; r.chan2Raw = 1500; r.chan3Raw = throttle; r.chan4Raw = 1500;
  for (let i = 5; i <= 8; ++i) r[`chan${i}Raw`] = 0;
  send(r);
}
/// Metres north and east of home → 1e-7 degrees.
const latlon = (north, east) => [Math.round((HOME.lat + north / 6378137 * 180 / Math.PI) * 1e7),
  Math.round((HOME.lon + east / (6378137 * Math.cos(HOME.lat * Math.PI / 180)) * 180 / Math.PI) * 1e7)];
function distanceFromHome() {
  const dn = (state.lat - HOME.lat) * Math.PI / 180 * 6378137;
  const de = (state.lon - HOME.lon) * Math.PI / 180 * 6378137 * Math.cos(HOME.lat * Math.PI / 180);
  return Math.hypot(dn, de);
}

async function uploadMission() {
  const C = common.MavCmd;
  const items = [
    [C.NAV_WAYPOINT, 0, 0, 0],                        // 0: home (ArduPilot overwrites it)
    [C.NAV_VTOL_TAKEOFF, 0, 0, TAKEOFF_ALT + 5],      // 1: climb to 20 m as a multicopter
    [C.NAV_WAYPOINT, 300, 0, CRUISE_ALT],             // 2: transition and fly 300 m north
    [C.NAV_WAYPOINT, 300, 300, CRUISE_ALT],           // 3: and 300 m east
    [C.NAV_VTOL_LAND, 0, 0, 0],                       // 4: back home, back-transition, land
  ];
  const count = new common.MissionCount();
  count.targetSystem = 1; count.targetComponent = 1; count.count = items.length; count.missionType = 0;
  state.missionRequested.clear(); state.acks.length = 0;
  const sent = new Set();
  const end = Date.now() + 30000;
  while (!state.acks.length) {
    if (Date.now() > end) throw new Error('mission upload timed out');
    if (!state.missionRequested.size) send(count);
    for (const s of state.missionRequested) {
      const [cmd, north, east, alt] = items[s];
      const [x, y] = latlon(north, east);
      const it = new common.MissionItemInt();
      Object.assign(it, { targetSystem: 1, targetComponent: 1, seq: s, frame: common.MavFrame.GLOBAL_RELATIVE_ALT,
        command: cmd, current: 0, autocontinue: 1, param1: 0, param2: 0, param3: 0, param4: 0, x, y, z: alt, missionType: 0 });
      send(it);
      sent.add(s);
    }
    state.missionRequested.clear();
    await sleep(100);
  }
  if (state.acks[0] !== 0) throw new Error(`mission rejected (MAV_MISSION_RESULT ${state.acks[0]})`);
  log(`mission of ${items.length} items uploaded`);
}

// ---- the flight ---------------------------------------------------------------------------------------
async function fly() {
  await new Promise((r) => socket.bind(port, '127.0.0.1', r));
  log(`listening on UDP 127.0.0.1:${port}`);
  await until(() => state.peer, 'the autopilot (a first MAVLink packet)', 120);
  for (const [id, hz] of [[33, 10], [74, 10], [245, 2], [2, 2]]) interval(id, hz);
  const rcTimer = setInterval(rc, 200);
  try {
    // Arm in QLOITER once the EKF and GPS allow it (ArduPilot refuses until then: retry).
    await until(() => state.boot_ms > 0, 'telemetry', 60);
    const armEnd = Date.now() + 180000;
    while (!state.armed) {
      if (Date.now() > armEnd) throw new Error('the autopilot never armed (see its PreArm messages)');
      for (const [id, hz] of [[33, 10], [74, 10], [245, 2], [2, 2]]) interval(id, hz);
      setMode(MODES.QLOITER);
      await sleep(300);
      command(common.MavCmd.COMPONENT_ARM_DISARM, [1]);
      await sleep(2000);
    }
    record.phases.armed_ms = now();
    log('armed in QLOITER');
    // Climb with the throttle stick above mid, then centre it (QLOITER holds the altitude).
    throttle = 1800;
    await until(() => state.alt >= TAKEOFF_ALT - 0.5, `a climb to ${TAKEOFF_ALT} m`, 120);
    throttle = 1500;
    record.phases.climbed_ms = now();
    log(`at ${state.alt.toFixed(2)} m: holding ${HOLD_S} s`);
    const settle = now() + 3000;  // the climb's overshoot settles first
    await until(() => now() >= settle, 'settling', 60);
    const hold = { start_ms: now(), min_alt: Infinity, max_alt: -Infinity, max_drift_m: 0 };
    while (now() < hold.start_ms + 1000 * HOLD_S) {
      hold.min_alt = Math.min(hold.min_alt, state.alt);
      hold.max_alt = Math.max(hold.max_alt, state.alt);
      hold.max_drift_m = Math.max(hold.max_drift_m, distanceFromHome());
      await sleep(10);
    }
    hold.end_ms = now();
    record.hold = hold;
    log(`held ${HOLD_S} s: altitude ${hold.min_alt.toFixed(2)}-${hold.max_alt.toFixed(2)} m`);
    // The AUTO mission.
    await uploadMission();
    setMode(MODES.AUTO);
    await until(() => state.mode === MODES.AUTO, 'AUTO mode', 20);
    record.phases.auto_ms = now();
    const said = (re) => record.statustext.some((s) => re.test(s.text));
    await until(() => said(/Transition done|Transition FW done/i) || state.vtol === 4, 'the forward transition', 600);
    record.phases.transition_done_ms = now();
    log(`transition done at airspeed ${state.airspeed.toFixed(1)} m/s`);
    await until(() => state.landed === 1 && !state.armed, 'the landing (landed and disarmed)', 900);
    record.phases.landed_ms = now();
    record.landing_distance_m = distanceFromHome();
    record.result = 'landed';
    log(`landed ${record.landing_distance_m.toFixed(2)} m from home and disarmed`);
  } finally {
    clearInterval(rcTimer);
    fs.writeFileSync(outFile, JSON.stringify(record, null, 2));
    socket.close();
  }
}

fly().then(() => process.exit(0)).catch((e) => {
  console.error(`ardupilot_flight: ${e.message}`);
  record.result = `failed: ${e.message}`;
  fs.writeFileSync(outFile, JSON.stringify(record, null, 2));
  process.exit(1);
});
